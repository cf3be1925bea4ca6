# shadelab_doctest_cases(TARGET LABELS label...): each doctest case of TARGET a CTest test of its
# own, named by the case, labelled LABELS and its TEST_SUITE (a chapter's name, or "framework").
#
# Found when CTest runs, not when the program is built: doctest's own doctest_discover_tests()
# runs the program after every link, once to list the cases and once more per case to learn its
# suite (ADD_LABELS), 76 runs of a program that loads the GL driver (libLLVM) each time, at the
# tail of a clean build. Here CTest runs it once per invocation and reads both from one XML list.
function(shadelab_doctest_cases target)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_cases.cmake)
  file(GENERATE OUTPUT ${script} CONTENT
"set(exe [==[$<TARGET_FILE:${target}>]==])
set(labels [==[${ARG_LABELS}]==])
include([==[${PROJECT_SOURCE_DIR}/cmake/DoctestCasesAdd.cmake]==])
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()
