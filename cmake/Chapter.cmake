# shadelab_add_chapter(DESCRIPTION "..." SOURCES main.cpp [LESSON file.cpp...] [USES NN_name...]
#                      [FRAMEWORK layer...] [EXERCISE file.cpp...] [PROBES probe.cpp...])
#
# Called from chapters/NN_name/CMakeLists.txt. Creates, for the chapter NN_name:
#   NN_name                the chapter's program (build/bin/NN_name)
#   NN_name_objects        the program's own sources (main.cpp: the Lesson and its registration),
#                          compiled once; the exercise program and the bench link the same objects
#   NN_name_library        the chapter's lesson library, which later chapters build on: the
#                          chapter's LESSON C++, or, without any, an interface library that passes
#                          on what it uses
#   NN_name_given_objects  with EXERCISE: the LESSON files the student does not rewrite, compiled
#                          once for the library, the exercise program and the grader's build
# USES names earlier chapters whose lesson libraries this one builds on; FRAMEWORK names
# framework libraries beyond shadelab_common, which every chapter links (no chapter needs one).
# EXERCISE names the LESSON files a student rewrites (their starters are in exercise/): then the
# program NN_name_exercise is built from those instead, against the solutions of the earlier
# chapters only (see Exercise.cmake).
# PROBES are programs of their own (each with a main()) that test the lesson's C++ without a
# window, for the grader's checks (grader_checks.json) and formula cases (chapter.json
# "formulas": "probe"): built as NN_name_STEM against the solution, and as NN_name_exercise_STEM
# from the student's files, in the build's probes/.
# The chapter's chapter.json has been checked by then (ChapterDeclarations.cmake); its tests are
# made from it in tests/, and tests of the chapter's own come after this call in its
# CMakeLists.txt (see shadelab_chapter_test).
function(shadelab_add_chapter)
  cmake_parse_arguments(ARG "" "DESCRIPTION" "SOURCES;LESSON;USES;FRAMEWORK;EXERCISE;PROBES"
                        ${ARGN})
  get_filename_component(name ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  if(NOT name MATCHES "^[0-9][0-9]_[a-z_]+$")
    message(FATAL_ERROR "Chapter folder '${name}' must be named NN_lower_case_name")
  endif()
  if(NOT ARG_DESCRIPTION)
    message(FATAL_ERROR "Chapter ${name} needs a one-line DESCRIPTION")
  endif()
  if(NOT name IN_LIST SHADELAB_DECLARED_CHAPTERS)
    message(FATAL_ERROR "Chapter ${name} was not read by chapters/chapter_declaration.py "
                        "(ChapterDeclarations.cmake): configure again")
  endif()

  set(uses)
  foreach(dep IN LISTS ARG_USES)
    list(APPEND uses ${dep}_library)
  endforeach()
  foreach(layer IN LISTS ARG_FRAMEWORK)
    list(APPEND uses shadelab_${layer})
  endforeach()

  # The lesson files a student does not rewrite are compiled once, into NN_name_given_objects:
  # the solution's library, the exercise program and the grader's build of a submission
  # (Exercise.cmake) all link those objects.
  set(given ${ARG_LESSON})
  set(answers)
  foreach(file IN LISTS ARG_EXERCISE)
    if(file IN_LIST given)
      list(REMOVE_ITEM given ${file})
      list(APPEND answers ${file})
    endif()
  endforeach()
  set(exported ${name}_library)
  if(answers AND given)
    add_library(${name}_given_objects OBJECT ${given})
    target_include_directories(${name}_given_objects PUBLIC ${SHADELAB_CHAPTERS_DIR})
    target_link_libraries(${name}_given_objects PUBLIC shadelab_common ${uses}
                                                PRIVATE shadelab_warnings)
    set(given $<TARGET_OBJECTS:${name}_given_objects>)
    list(APPEND exported ${name}_given_objects)
  endif()
  if(ARG_LESSON)
    add_library(${name}_library STATIC ${given} ${answers})
    target_include_directories(${name}_library PUBLIC ${SHADELAB_CHAPTERS_DIR})
    target_link_libraries(${name}_library PUBLIC shadelab_common ${uses}
                                          PRIVATE shadelab_warnings)
  else()
    add_library(${name}_library INTERFACE)
    target_link_libraries(${name}_library INTERFACE shadelab_common ${uses})
  endif()
  set(uses ${name}_library)

  shadelab_chapter_executable(${name} ${name} "${ARG_DESCRIPTION}" ${CMAKE_CURRENT_SOURCE_DIR}
                              SOURCES ${ARG_SOURCES} LIBRARIES ${uses})

  # A chapter with equations of its own has its model in the reference renderer in its folder,
  # reference_model.cpp (reference/reference_model.hpp): compiled into shadelab_reference with
  # the chapter's name, under which its SHADELAB_REFERENCE_MODEL registers the model.
  set(reference_model ${CMAKE_CURRENT_SOURCE_DIR}/reference_model.cpp)
  if(EXISTS ${reference_model} AND TARGET shadelab_reference)
    target_sources(shadelab_reference PRIVATE ${reference_model})
    target_include_directories(shadelab_reference PRIVATE ${SHADELAB_CHAPTERS_DIR})
    # Never in a unity batch: each file has its own SHADELAB_CHAPTER_NAME, and the anonymous
    # namespaces of several chapters' models may hold the same names.
    set_source_files_properties(${reference_model} TARGET_DIRECTORY shadelab_reference PROPERTIES
                                COMPILE_DEFINITIONS "SHADELAB_CHAPTER_NAME=\"${name}\""
                                SKIP_UNITY_BUILD_INCLUSION ON)
  endif()

  # A chapter with bench suites declares them in its folder, bench.cpp (bench/suite.hpp), with
  # any bench_*.cpp beside it: compiled into the object library NN_name_bench with the chapter's
  # name, under which its SHADELAB_BENCH_SUITE registers them. shadelab_bench links every such
  # library's objects (bench/CMakeLists.txt): a static archive would leave out the objects
  # nothing calls by name. Their code lives in an anonymous namespace, or, shared between the
  # files, in SHADELAB_BENCH_NAMESPACE (bench_NN_name): a copied chapter's links beside the
  # original.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench.cpp)
    file(GLOB bench_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
    add_library(${name}_bench OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/bench.cpp ${bench_parts})
    target_include_directories(${name}_bench PRIVATE ${SHADELAB_CHAPTERS_DIR})
    target_compile_definitions(${name}_bench PRIVATE SHADELAB_CHAPTER_NAME="${name}"
                                                     SHADELAB_BENCH_NAMESPACE=bench_${name})
    # Compiled as one unit (cmake/CompileTime.cmake): each file builds view JSON, and
    # nlohmann/json's templates cost each unit that instantiates them seconds.
    if(SHADELAB_UNITY)
      set_target_properties(${name}_bench PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    endif()
    target_link_libraries(${name}_bench PUBLIC ${uses} shadelab_reference
                                        PRIVATE shadelab_warnings)
    set_property(GLOBAL APPEND PROPERTY SHADELAB_BENCH_SUITES ${name}_bench)
  endif()

  set_property(GLOBAL APPEND PROPERTY SHADELAB_CHAPTERS ${name})
  set_property(GLOBAL PROPERTY SHADELAB_CHAPTER_USES_${name} ${ARG_USES})
  # A probe's own unit (its cases) is compiled once, into NN_name_STEM_objects, and linked by
  # the solution's probe, the exercise's and the grader's build of a submission's (exported,
  # as the given objects are): only the lesson objects beside it differ.
  foreach(probe IN LISTS ARG_PROBES)
    get_filename_component(stem ${probe} NAME_WE)
    add_library(${name}_${stem}_objects OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/${probe})
    target_include_directories(${name}_${stem}_objects PRIVATE ${SHADELAB_CHAPTERS_DIR})
    target_link_libraries(${name}_${stem}_objects PRIVATE ${uses} shadelab_warnings)
    list(APPEND exported ${name}_${stem}_objects)
    shadelab_probe_executable(${name}_${stem} ${CMAKE_CURRENT_SOURCE_DIR}/${probe}
                              $<TARGET_OBJECTS:${name}_${stem}_objects> ${uses})
    # Building the chapter builds its probes: grading it runs the solution's and links the
    # student's from the probe's objects (`./shadelab grade NN` builds only the chapters).
    add_dependencies(${name} ${name}_${stem})
  endforeach()

  if(ARG_EXERCISE)
    # An exercise's program reuses the solution program's objects (its main.cpp).
    list(APPEND exported ${name}_objects)
    list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE sources)
    list(TRANSFORM ARG_LESSON PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE lesson)
    list(TRANSFORM ARG_PROBES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE probes)
    set(call "shadelab_add_exercise(NAME ${name} DESCRIPTION \"${ARG_DESCRIPTION}\"
  CHAPTER_DIR ${CMAKE_CURRENT_SOURCE_DIR} SOURCES ${sources} LESSON ${lesson}
  EXERCISE ${ARG_EXERCISE} USES ${ARG_USES} PROBES ${probes})\n")
    # The same call, recorded for the grader's own build of submitted C++ (Exercise.cmake).
    set_property(GLOBAL APPEND_STRING PROPERTY SHADELAB_EXERCISE_CALLS "${call}")
    cmake_language(EVAL CODE "${call}")
  endif()
  # What the grader's build of submitted C++ imports from this build (the top-level
  # CMakeLists.txt exports them to shadelab-targets.cmake).
  set_property(GLOBAL APPEND PROPERTY SHADELAB_CHAPTER_EXPORTS ${exported})
endfunction()

# shadelab_chapter_test(NAME name COMMAND command... [LABELS label...] [PROPERTIES prop value...]
#                       [STARTER])
# A test of the chapter's own, declared in its CMakeLists.txt after shadelab_add_chapter: named
# NAME, labelled with the chapter (so `ctest -L NN_name` runs it) and LABELS. COMMAND may name
# the test tools of tests/ (image_check, ...) and any program by target name; SHADELAB_TEST_OUTPUT
# is the folder for what tests write.
# STARTER: the test checks the exercise's starter as the tutorial hands it out (that it fails,
# say). A course copy has the student's work in exercise/ instead, so there it is not declared.
function(shadelab_chapter_test)
  cmake_parse_arguments(ARG "STARTER" "NAME" "COMMAND;LABELS;PROPERTIES" ${ARGN})
  if(ARG_STARTER AND SHADELAB_COURSE_COPY)
    return()
  endif()
  get_filename_component(chapter ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${chapter};${ARG_LABELS}" ${ARG_PROPERTIES})
  set_property(GLOBAL APPEND PROPERTY SHADELAB_CHAPTER_TESTS_${chapter} ${ARG_NAME})
endfunction()

set(SHADELAB_TEST_OUTPUT ${CMAKE_BINARY_DIR}/test-output)
include(${CMAKE_CURRENT_LIST_DIR}/ChapterDeclarations.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/CourseCopy.cmake)
