# shadelab_add_chapter(DESCRIPTION "..." SOURCES main.cpp [LESSON file.cpp...] [USES NN_name...]
#                      [FRAMEWORK layer...] [EXERCISE file.cpp...] [PROBES probe.cpp...])
#
# Called from chapters/NN_name/CMakeLists.txt. Creates the executable NN_name (in build/bin) and,
# the library lesson_NN_name that later chapters build on: the chapter's LESSON C++, or, without
# any, an interface library that passes on what it uses. USES names earlier chapters whose lesson
# libraries this one builds on; FRAMEWORK names framework libraries beyond common (`lighting`:
# shadelab_lighting, see common/CMakeLists.txt). EXERCISE names the LESSON
# files a student rewrites (their starters are in exercise/): then NN_name_exercise is built from
# those instead, against the solutions of the earlier chapters only (see Exercise.cmake).
# PROBES are programs of their own (each with a main()) that test the lesson's C++ without a
# window, for the grader's checks (grader_checks.json): built as NN_name_STEM against the
# solution, and as NN_name_exercise_STEM from the student's files, in the build's probes/.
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
  shadelab_read_chapter_declaration(${name} ${CMAKE_CURRENT_SOURCE_DIR})

  set(uses)
  foreach(dep IN LISTS ARG_USES)
    list(APPEND uses lesson_${dep})
  endforeach()
  foreach(layer IN LISTS ARG_FRAMEWORK)
    list(APPEND uses shadelab_${layer})
  endforeach()

  # The lesson files a student does not rewrite are compiled once, into lesson_NN_given: the
  # solution's library, the exercise program and the grader's build of a submission
  # (Exercise.cmake) all link those objects.
  set(given ${ARG_LESSON})
  set(answers)
  foreach(file IN LISTS ARG_EXERCISE)
    if(file IN_LIST given)
      list(REMOVE_ITEM given ${file})
      list(APPEND answers ${file})
    endif()
  endforeach()
  if(answers AND given)
    add_library(lesson_${name}_given OBJECT ${given})
    target_include_directories(lesson_${name}_given PUBLIC ${SHADELAB_CHAPTERS_DIR})
    target_link_libraries(lesson_${name}_given PUBLIC shadelab_common ${uses}
                                               PRIVATE shadelab_warnings)
    set(given $<TARGET_OBJECTS:lesson_${name}_given>)
  endif()
  if(ARG_LESSON)
    add_library(lesson_${name} STATIC ${given} ${answers})
    target_include_directories(lesson_${name} PUBLIC ${SHADELAB_CHAPTERS_DIR})
    target_link_libraries(lesson_${name} PUBLIC shadelab_common ${uses}
                                         PRIVATE shadelab_warnings)
  else()
    add_library(lesson_${name} INTERFACE)
    target_link_libraries(lesson_${name} INTERFACE shadelab_common ${uses})
  endif()
  set(uses lesson_${name})

  shadelab_chapter_executable(${name} ${name} "${ARG_DESCRIPTION}" ${CMAKE_CURRENT_SOURCE_DIR}
                              SOURCES ${ARG_SOURCES} LIBRARIES ${uses})

  set_property(GLOBAL APPEND PROPERTY SHADELAB_CHAPTERS ${name})
  foreach(probe IN LISTS ARG_PROBES)
    get_filename_component(stem ${probe} NAME_WE)
    shadelab_probe_executable(${name}_${stem} ${CMAKE_CURRENT_SOURCE_DIR}/${probe} ${uses})
  endforeach()

  if(ARG_EXERCISE)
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
endfunction()

# shadelab_read_chapter_declaration(NAME DIR): checks DIR/chapter.json, what the chapter declares
# about itself beyond its build: the reference's equations and accuracy bounds, and its known
# mistakes (see CONTRIBUTING.md, "Adding a chapter"); tests/CMakeLists.txt reads the same file for
# the tests it declares. A missing declaration is a configure error, never a default taken from
# another chapter.
function(shadelab_read_chapter_declaration name dir)
  set(file ${dir}/chapter.json)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "Chapter ${name} has no chapter.json: every chapter declares its "
                        "reference equations, accuracy bounds and known mistakes there "
                        "(CONTRIBUTING.md, \"Adding a chapter\")")
  endif()
  file(READ ${file} json)
  string(JSON equations ERROR_VARIABLE error GET "${json}" reference equations)
  if(error OR equations STREQUAL "")
    message(FATAL_ERROR "${file}: no \"reference\": {\"equations\": ...}: declare which of the "
                        "reference's equations (reference/lighting_model.hpp, enum Equations) "
                        "the chapter computes")
  endif()
  foreach(key max p99)
    string(JSON bound ERROR_VARIABLE error GET "${json}" reference bounds ${key})
    if(error OR NOT bound MATCHES "^[0-9]+$")
      message(FATAL_ERROR "${file}: \"reference\": {\"bounds\": {\"${key}\": N}} is missing or "
                          "not a whole number of 8-bit units")
    endif()
  endforeach()
  string(JSON mutations ERROR_VARIABLE error GET "${json}" mutations)
  if(error)
    message(FATAL_ERROR "${file}: no \"mutations\" list (the chapter's known mistakes)")
  endif()
endfunction()
