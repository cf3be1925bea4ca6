# shadelab_add_chapter(DESCRIPTION "..." SOURCES main.cpp [LESSON file.cpp...] [USES NN_name...]
#                      [EXERCISE file.cpp...])
#
# Called from chapters/NN_name/CMakeLists.txt. Creates the executable NN_name (in build/bin) and,
# when the chapter's lesson includes C++ that later chapters reuse, a library lesson_NN_name.
# USES names earlier chapters whose lesson libraries this one builds on. EXERCISE names the LESSON
# files a student rewrites (their starters are in exercise/): then NN_name_exercise is built from
# those instead, against the solutions of the earlier chapters only (see Exercise.cmake).
function(shadelab_add_chapter)
  cmake_parse_arguments(ARG "" "DESCRIPTION" "SOURCES;LESSON;USES;EXERCISE" ${ARGN})
  get_filename_component(name ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  if(NOT name MATCHES "^[0-9][0-9]_[a-z_]+$")
    message(FATAL_ERROR "Chapter folder '${name}' must be named NN_lower_case_name")
  endif()
  if(NOT ARG_DESCRIPTION)
    message(FATAL_ERROR "Chapter ${name} needs a one-line DESCRIPTION")
  endif()

  set(uses)
  foreach(dep IN LISTS ARG_USES)
    list(APPEND uses lesson_${dep})
  endforeach()

  if(ARG_LESSON)
    add_library(lesson_${name} STATIC ${ARG_LESSON})
    target_include_directories(lesson_${name} PUBLIC ${SHADELAB_CHAPTERS_DIR})
    target_link_libraries(lesson_${name} PUBLIC shadelab_common ${uses}
                                         PRIVATE shadelab_warnings)
    set(uses lesson_${name})
  endif()

  shadelab_chapter_executable(${name} ${name} "${ARG_DESCRIPTION}" ${CMAKE_CURRENT_SOURCE_DIR}
                              SOURCES ${ARG_SOURCES} LIBRARIES ${uses})

  set_property(GLOBAL APPEND PROPERTY SHADELAB_CHAPTERS ${name})

  if(ARG_EXERCISE)
    list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE sources)
    list(TRANSFORM ARG_LESSON PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE lesson)
    set(call "shadelab_add_exercise(NAME ${name} DESCRIPTION \"${ARG_DESCRIPTION}\"
  CHAPTER_DIR ${CMAKE_CURRENT_SOURCE_DIR} SOURCES ${sources} LESSON ${lesson}
  EXERCISE ${ARG_EXERCISE} USES ${ARG_USES})\n")
    # The same call, recorded for the grader's own build of submitted C++ (Exercise.cmake).
    set_property(GLOBAL APPEND_STRING PROPERTY SHADELAB_EXERCISE_CALLS "${call}")
    cmake_language(EVAL CODE "${call}")
  endif()
endfunction()
