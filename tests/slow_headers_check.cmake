# The header-only libraries that are slow to compile are included in one unit each (see
# CONTRIBUTING.md, "Build time"): CLI11 in common/core/arguments.cpp, <regex> in
# common/core/pattern.cpp. Anywhere else they put seconds back into every unit that includes them.
#   cmake -DROOT=source_dir -P slow_headers_check.cmake
cmake_minimum_required(VERSION 3.20)
set(problems "")
function(check header home instead)
  file(GLOB_RECURSE sources ${ROOT}/common/*pp ${ROOT}/reference/*pp ${ROOT}/grader/*pp
       ${ROOT}/tests/*pp ${ROOT}/bench/*pp ${ROOT}/chapters/*pp)
  foreach(source IN LISTS sources)
    if(source STREQUAL "${ROOT}/${home}")
      continue()
    endif()
    file(STRINGS ${source} lines REGEX "^#include <${header}")
    if(lines)
      string(APPEND problems "\n  ${source}: #include <${header}: use ${instead} (${home})")
    endif()
  endforeach()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()
check("CLI/" common/core/arguments.cpp shadelab::Arguments)
check("regex>" common/core/pattern.cpp shadelab::Pattern)
if(problems)
  message(FATAL_ERROR "slow headers included outside their one unit:${problems}")
endif()
message(STATUS "slow headers: each in its one unit")
