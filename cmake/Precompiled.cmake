# Precompiled headers. Most of a compile here is GCC parsing the C++20 standard library and GLM,
# about a second per unit over some 150 units; precompiling them once halves a chapter's compile
# (measured: chapters/05_lambert/main.cpp, 1.97 s -> 0.95 s). nlohmann/json and CLI11 stay out:
# their cost is instantiating templates, which a precompiled header does not save, and loading a
# larger header costs the units that do not use them.
#
# On by default with GCC. The clang build (CI's portability build) compiles without, so that a
# unit which forgets an include fails there instead of working by accident.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(default ON)
else()
  set(default OFF)
endif()
option(SHADELAB_PCH "Precompile the standard library and GLM headers" ${default})

if(SHADELAB_PCH)
  # The target that owns the precompiled header; the others reuse it, so it is built once.
  add_library(shadelab_precompiled OBJECT ${CMAKE_CURRENT_LIST_DIR}/precompiled.cpp)
  # Compiled with the flags of the targets that reuse it: GCC refuses a header precompiled with
  # other ones (-Wpedantic, for one, changes a predefined macro).
  target_link_libraries(shadelab_precompiled PRIVATE glm::glm shadelab_warnings)
  target_precompile_headers(shadelab_precompiled PRIVATE ${CMAKE_CURRENT_LIST_DIR}/precompiled.hpp)
endif()

# shadelab_precompile_targets(DIR): every C++ target defined under DIR reuses the precompiled
# header, so a new chapter's targets get it without a line of their own. A unit compiled with
# other optimisation flags (command_line.cpp's -O0) cannot use it: it is left out, and parses
# the headers as usual.
function(shadelab_precompile_targets dir)
  if(NOT SHADELAB_PCH)
    return()
  endif()
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(sources ${target} SOURCES)
    if(target STREQUAL "shadelab_precompiled" OR type STREQUAL "INTERFACE_LIBRARY"
       OR type STREQUAL "UTILITY" OR NOT sources MATCHES "[.]cpp")
      continue()
    endif()
    target_precompile_headers(${target} REUSE_FROM shadelab_precompiled)
    foreach(source IN LISTS sources)
      get_source_file_property(options ${source} DIRECTORY ${dir} COMPILE_OPTIONS)
      if(options MATCHES "-O0")
        set_source_files_properties(${source} DIRECTORY ${dir} PROPERTIES
                                    SKIP_PRECOMPILE_HEADERS ON)
      endif()
    endforeach()
  endforeach()
  get_property(subdirectories DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    shadelab_precompile_targets(${subdirectory})
  endforeach()
endfunction()
