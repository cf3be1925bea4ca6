# Exercises: a chapter's main.cpp built with the student's versions of its lesson files.
#
# shadelab_add_exercise(NAME NN_name DESCRIPTION "..." CHAPTER_DIR dir SOURCES abs... LESSON abs...
#                       EXERCISE file... USES NN_name...)
# builds NN_name_exercise from SOURCES plus the LESSON files, where each file named in EXERCISE is
# taken from SHADELAB_EXERCISE_ROOT/NN_name/ (the student's folder) instead of the chapter. It links
# only the SOLUTION lesson libraries of earlier chapters, so one unfinished exercise never breaks
# the next chapter's.
#
# The main build calls it with SHADELAB_EXERCISE_ROOT unset: the starters in chapters/NN/exercise/.
# The grader compiles submissions in its own build directory (grader/exercise_build), which
# imports the main build's libraries (shadelab-targets.cmake) and replays the same calls from
# shadelab-exercises.cmake with SHADELAB_EXERCISE_ROOT pointing at a copy of the submission.
# shadelab_chapter_executable(TARGET NAME DESCRIPTION CHAPTER_DIR SOURCES... LIBRARIES ...
#                             [MAIN_FROM TARGET] [OBJECTS object...]):
# one chapter program, the solution's or an exercise's: what main.cpp is told about its chapter.
# Its SOURCES are compiled once, into the object library TARGET_objects. MAIN_FROM names
# another program's TARGET_objects whose main.cpp this one reuses (an exercise: the same file
# with the same flags, not compiled twice); OBJECTS are compiled elsewhere too.
function(shadelab_chapter_executable target name description chapter_dir)
  cmake_parse_arguments(ARG "" "MAIN_FROM" "SOURCES;LIBRARIES;OBJECTS" ${ARGN})
  get_filename_component(chapters_dir ${chapter_dir} DIRECTORY)
  # The executable adds common's main() (shadelab_lesson_main) to these objects.
  add_library(${target}_objects OBJECT ${ARG_SOURCES})
  target_link_libraries(${target}_objects PUBLIC shadelab_common ${ARG_LIBRARIES}
                                          PRIVATE shadelab_warnings)
  target_include_directories(${target}_objects PRIVATE ${chapters_dir})
  target_compile_definitions(${target}_objects PRIVATE
    SHADELAB_CHAPTER_NAME="${name}"
    SHADELAB_CHAPTER_DESCRIPTION="${description}"
    SHADELAB_CHAPTER_DIR="${chapter_dir}"
    SHADELAB_CHAPTERS_DIR="${chapters_dir}")
  if(ARG_MAIN_FROM)
    add_executable(${target} $<TARGET_OBJECTS:${ARG_MAIN_FROM}> $<TARGET_OBJECTS:${target}_objects>
                             ${ARG_OBJECTS})
  else()
    add_executable(${target} $<TARGET_OBJECTS:${target}_objects> ${ARG_OBJECTS})
  endif()
  target_link_libraries(${target} PRIVATE shadelab_lesson_main shadelab_common ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()

# shadelab_probe_executable(TARGET probe.cpp SOURCES_OR_LIBRARIES...): a chapter's probe (see
# Chapter.cmake), in the build's probes/ folder, apart from the chapter programs in bin/.
# The probe's own unit comes compiled among them (Chapter.cmake's NN_name_STEM_objects); `probe`
# names its source, whose chapter's parent folder is the include path.
function(shadelab_probe_executable target probe)
  get_filename_component(chapter_dir ${probe} DIRECTORY)
  get_filename_component(chapters_dir ${chapter_dir} DIRECTORY)
  set(sources)
  set(libraries)
  foreach(item IN LISTS ARGN)
    if(item MATCHES "[.]cpp$" OR item MATCHES "^[$]<TARGET_OBJECTS:")
      list(APPEND sources ${item})
    else()
      list(APPEND libraries ${item})
    endif()
  endforeach()
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${chapters_dir})
  target_link_libraries(${target} PRIVATE shadelab_common ${libraries} shadelab_warnings)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/probes)
endfunction()

function(shadelab_add_exercise)
  cmake_parse_arguments(ARG "" "NAME;DESCRIPTION;CHAPTER_DIR"
                        "SOURCES;LESSON;EXERCISE;USES;PROBES" ${ARGN})
  # The grader builds each chapter's exercise on its own (SHADELAB_EXERCISE_ONLY), in a sandbox
  # that shows only that chapter and the ones before it.
  if(SHADELAB_EXERCISE_ONLY AND NOT ARG_NAME STREQUAL SHADELAB_EXERCISE_ONLY)
    return()
  endif()
  if(SHADELAB_EXERCISE_ROOT)
    set(student_dir ${SHADELAB_EXERCISE_ROOT}/${ARG_NAME})
  else()
    set(student_dir ${ARG_CHAPTER_DIR}/exercise)
  endif()
  # Only the student's files are compiled here. What the student does not write comes compiled
  # (Chapter.cmake): the chapter's other lesson files (NN_name_given_objects) and its main.cpp
  # (NN_name_objects), this build's own targets in the main build and imported from the main
  # build in the grader's. Their objects only: the targets' usage requirements include the
  # solution's library.
  set(objects)
  if(TARGET ${ARG_NAME}_given_objects)
    list(APPEND objects $<TARGET_OBJECTS:${ARG_NAME}_given_objects>)
  endif()
  set(sources)
  foreach(file IN LISTS ARG_LESSON)
    get_filename_component(base ${file} NAME)
    if(base IN_LIST ARG_EXERCISE)
      list(APPEND sources ${student_dir}/${base})
    elseif(NOT TARGET ${ARG_NAME}_given_objects)
      list(APPEND sources ${file})
    endif()
  endforeach()
  foreach(file IN LISTS ARG_EXERCISE)
    if(NOT EXISTS ${student_dir}/${file})
      message(STATUS "exercise ${ARG_NAME}: ${student_dir}/${file} is missing; not built")
      return()
    endif()
  endforeach()
  set(uses)
  foreach(dep IN LISTS ARG_USES)
    list(APPEND uses ${dep}_library)
  endforeach()
  if(TARGET ${ARG_NAME}_objects)
    shadelab_chapter_executable(${ARG_NAME}_exercise ${ARG_NAME} "${ARG_DESCRIPTION}"
                                ${ARG_CHAPTER_DIR} SOURCES ${sources} OBJECTS ${objects}
                                LIBRARIES ${uses} MAIN_FROM ${ARG_NAME}_objects)
  else()
    shadelab_chapter_executable(${ARG_NAME}_exercise ${ARG_NAME} "${ARG_DESCRIPTION}"
                                ${ARG_CHAPTER_DIR} SOURCES ${ARG_SOURCES} ${sources}
                                OBJECTS ${objects} LIBRARIES ${uses})
  endif()
  # The probes, built from the same lesson files (the student's where they are the exercise),
  # and from the same objects: a student's file is compiled once, however many probes there are.
  if(TARGET ${ARG_NAME}_objects)
    set(lesson_objects $<TARGET_OBJECTS:${ARG_NAME}_exercise_objects>)
  else()
    set(lesson_objects ${sources})  # the exercise's objects hold main.cpp too
  endif()
  foreach(probe IN LISTS ARG_PROBES)
    get_filename_component(stem ${probe} NAME_WE)
    shadelab_probe_executable(${ARG_NAME}_exercise_${stem} ${probe}
                              $<TARGET_OBJECTS:${ARG_NAME}_${stem}_objects> ${lesson_objects}
                              ${objects} ${uses})
  endforeach()
endfunction()
