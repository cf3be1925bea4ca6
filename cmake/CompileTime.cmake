# Compile time. A clean build of a fresh clone has to stay short on a 2-core machine (issue 10:
# under 2 minutes), and most of a unit's compile here was GCC parsing the same headers again:
# the C++20 standard library and GLM, about a second per unit over some 150 units. Three
# measures, the first two applied by shadelab_speed_up_targets() to every target, so a new
# chapter gets them without a line of its own:
#
# - A precompiled header (cmake/precompiled.hpp), built once and reused by every C++ target:
#   chapters/05_lambert/main.cpp compiles in 0.95 s instead of 1.97 s. nlohmann/json and CLI11
#   stay out: their cost is instantiating templates, which precompiling does not save, and a
#   larger header costs the units that do not use them (measured). GCC only: the clang build
#   (CI's portability build) compiles without, so a unit that forgets an include fails there
#   instead of working by accident.
# - Unity batches for the targets of four units or more (the framework, the reference, the
#   grader, the bench, the unit tests): a batch of SHADELAB_UNITY_BATCH files is compiled as one
#   unit, so its headers and their templates are compiled once per batch. Framework developers
#   who edit common/ all day may prefer -DSHADELAB_UNITY=OFF: an edited file then recompiles
#   alone.
# - LLVM's linker, lld, where it is installed (tools/install_packages.sh installs it): it links a
#   chapter in 0.24 s where GNU ld takes 1.23 s (bin/10_light_culling), over some 40 programs.
#
# - Code whose time goes to other code is compiled at -O1 instead of -O2: the grader and the
#   test and bench drivers, whose time is the programs they start, and the framework, whose
#   work per frame is a few uniforms and a draw call for each object (the pixels are the GL
#   driver's) and whose image files and comparisons are a few hundred thousand pixels. Every
#   target whose own files all live in grader/, tests/, bench/ or common/. Their units are the
#   largest of the build (nlohmann/json, doctest, stb_image): the grader's first unity batch
#   compiles in 21 s at -O1 against 31 s at -O2, the framework's first in 8.5 s against 11.2
#   (GCC 12). What is measured stays at -O2: the chapters' programs and lesson libraries (the
#   code a bench row times), a chapter's bench files (03's times the inline glm::mat3(model)
#   beside the lesson's forms) and the reference renderer, which renders every reference view
#   in double precision. shadelab_speed_up_targets() applies it.
#
# Fresh clone, `time ./shadelab build`: 236 s before, 94 s with all three (and the slow
# header-only libraries compiled once, CONTRIBUTING.md "Build time"). They change how the code
# is built, never what it computes: the test suite passes either way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(default ON)
else()
  set(default OFF)
endif()
option(SHADELAB_PCH "Precompile the standard library and GLM headers" ${default})
option(SHADELAB_UNITY "Compile the framework, reference, grader and bench in unity batches" ON)
set(SHADELAB_UNITY_BATCH 8 CACHE STRING "Source files per unity batch")

include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=lld SHADELAB_HAVE_LLD)
if(SHADELAB_HAVE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

if(SHADELAB_PCH)
  # The target that owns the precompiled header; the others reuse it, so it is built once.
  add_library(shadelab_precompiled OBJECT ${CMAKE_CURRENT_LIST_DIR}/precompiled.cpp)
  # Compiled with the flags of the targets that reuse it: GCC refuses a header precompiled with
  # other ones (-Wpedantic, for one, changes a predefined macro).
  target_link_libraries(shadelab_precompiled PRIVATE glm::glm shadelab_warnings)
  target_precompile_headers(shadelab_precompiled PRIVATE ${CMAKE_CURRENT_LIST_DIR}/precompiled.hpp)
endif()

# shadelab_compile_unoptimised(FILE...): units of the current directory that are CLI11 and no
# work worth optimising (common/core/arguments.cpp). CLI11 is header-only and its templates are
# slow to optimise and to describe in debug information; parsing a command line takes
# microseconds either way. tests/golden_check.cpp, when it included CLI11: 11.4 s at -O2 -g1,
# 7.4 s at -O0 -g1, 5.5 s at -O0 without debug information (GCC 12). Debug builds keep theirs.
function(shadelab_compile_unoptimised)
  set_source_files_properties(${ARGN} PROPERTIES
                              COMPILE_OPTIONS "-O0;$<$<NOT:$<CONFIG:Debug>>:-g0>")
endfunction()

# shadelab_speed_up_targets(DIR): the precompiled header and unity batches for every C++ target
# defined under DIR. Units of one batch share a scope: two files of a target must not define the
# same name in their anonymous namespaces. The unoptimised units cannot use a header precompiled
# with -O2 and are left out of both.
function(shadelab_speed_up_targets dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(sources ${target} SOURCES)
    if(target STREQUAL "shadelab_precompiled" OR type STREQUAL "INTERFACE_LIBRARY"
       OR type STREQUAL "UTILITY" OR NOT sources MATCHES "[.]cpp")
      continue()
    endif()
    set(own_units 0)
    set(own_sources_drive TRUE)
    foreach(source IN LISTS sources)
      if(NOT source MATCHES "[.]cpp$")
        continue()
      endif()
      if(NOT IS_ABSOLUTE ${source})
        set(source ${dir}/${source})
      endif()
      if(NOT source MATCHES "^${PROJECT_SOURCE_DIR}/(grader|tests|bench|common)/")
        set(own_sources_drive FALSE)
      endif()
      get_source_file_property(options ${source} DIRECTORY ${dir} COMPILE_OPTIONS)
      if(options MATCHES "-O0")
        set_source_files_properties(${source} DIRECTORY ${dir} PROPERTIES
                                    SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
      else()
        math(EXPR own_units "${own_units} + 1")
      endif()
    endforeach()
    if(SHADELAB_PCH)
      target_precompile_headers(${target} REUSE_FROM shadelab_precompiled)
    endif()
    if(own_units GREATER 0 AND own_sources_drive)
      # Later on the command line than the configuration's -O2, so it wins; the same
      # precompiled header serves both (GCC checks the macros -O defines, which are the same).
      target_compile_options(${target} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1>)
    endif()
    if(SHADELAB_UNITY AND own_units GREATER 3)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON
                                                 UNITY_BUILD_BATCH_SIZE ${SHADELAB_UNITY_BATCH})
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    shadelab_speed_up_targets(${subdirectory})
  endforeach()
endfunction()
