# ./shadelab test PRESET runs that preset's tests: `./shadelab test grader -N` lists what ctest
# --preset grader lists (not slow: it may try to install Chromium first). (The driver once clobbered its $preset while building, and every
# `./shadelab test X` ran the default suite instead, CI's grader suite included.)
#   cmake -DROOT=source_dir -P driver_presets_check.cmake
cmake_minimum_required(VERSION 3.20)
foreach(preset grader extension)
  # Without building: the check is which preset the driver hands ctest, and a build from inside
  # the suite would race the suite's own (45 s of the default suite when sources had changed).
  execute_process(COMMAND ${CMAKE_COMMAND} -E env SHADELAB_DRIVER_NO_BUILD=1
                          ${ROOT}/shadelab test ${preset} -N WORKING_DIRECTORY ${ROOT}
                  OUTPUT_VARIABLE driver RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "./shadelab test ${preset} -N failed (exit ${rc})")
  endif()
  execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --preset ${preset} -N
                  WORKING_DIRECTORY ${ROOT} OUTPUT_VARIABLE direct)
  string(REGEX MATCH "Total Tests: [0-9]+" driver_total "${driver}")
  string(REGEX MATCH "Total Tests: [0-9]+" direct_total "${direct}")
  if(NOT driver_total STREQUAL direct_total OR driver_total STREQUAL "")
    message(FATAL_ERROR "./shadelab test ${preset} lists '${driver_total}', ctest --preset "
                        "${preset} lists '${direct_total}': the driver ran another preset")
  endif()
  message(STATUS "./shadelab test ${preset}: ${driver_total}")
endforeach()
