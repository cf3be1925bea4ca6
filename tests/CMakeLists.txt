# Tests, in four kinds, each labelled with its chapter so `ctest -L 02_smooth_normals` runs one
# chapter's tests:
#   unit       doctest checks of the framework's and the lessons' math
#   golden     every view of every chapter against its committed golden PNG (llvmpipe), and again
#              on softpipe, a different rasterizer (label softpipe)
#   mismatch   one-step-wrong shaders that must FAIL the golden comparison
#   errors     bad input must give a one-line message and the right exit code
# plus a float-target (PFM) smoke render per chapter. The tests are made from what each chapter
# declares in its chapter.json, read once at configure time (cmake/ChapterDeclarations.cmake:
# the SHADELAB_DECLARED_* variables), and the window path per chapter; tests of one chapter's
# own (chapter 09's std140 layout, chapter 10's culling) are declared in that chapter's
# CMakeLists.txt with the tools built here.
set(TEST_OUTPUT ${SHADELAB_TEST_OUTPUT})

add_executable(golden_check golden_check.cpp)
target_link_libraries(golden_check PRIVATE shadelab_common shadelab_warnings)
add_executable(image_check image_check.cpp)
target_link_libraries(image_check PRIVATE shadelab_common shadelab_warnings)

get_property(chapters GLOBAL PROPERTY SHADELAB_CHAPTERS)
find_program(XVFB_RUN xvfb-run)

# --- unit tests ----------------------------------------------------------------------------
include(DoctestCases)
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${unit_sources})
set(lesson_libraries)
foreach(chapter IN LISTS chapters)
  list(APPEND lesson_libraries ${chapter}_library)
endforeach()
# shadelab_reference: chapter 12's energy test integrates the reference's BRDF.
target_link_libraries(unit_tests PRIVATE doctest_main shadelab_common shadelab_reference
                                         shadelab_chapter_declaration ${lesson_libraries}
                                         shadelab_warnings)
target_compile_definitions(unit_tests PRIVATE
  SHADELAB_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  SHADELAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_library(doctest_main STATIC unit_main/doctest_main.cpp)
target_link_libraries(doctest_main PUBLIC doctest::doctest)
# doctest's runner: templates that take seconds to optimise, for a loop over the cases.
shadelab_compile_unoptimised(unit_main/doctest_main.cpp)
# Each TEST_SUITE name (a chapter's name, or "framework") becomes a CTest label.
shadelab_doctest_cases(unit_tests LABELS unit)
# Chapter 12's energy figures as JSON, for the book's {{computed energy_figures KEY}} (the same
# sweep that unit/energy_test.cpp checks, from energy_sweep.hpp): the page computes, not copies.
add_executable(energy_figures energy_figures.cpp)
target_link_libraries(energy_figures PRIVATE shadelab_reference shadelab_warnings)
set_target_properties(energy_figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# --- golden images ------------------------------------------------------------------------------
foreach(chapter IN LISTS chapters)
  file(GLOB views CONFIGURE_DEPENDS ${SHADELAB_CHAPTERS_DIR}/${chapter}/views/*.json)
  foreach(view IN LISTS views)
    get_filename_component(name ${view} NAME_WE)
    set(args --exe $<TARGET_FILE:${chapter}> --view ${view} --golden ${SHADELAB_CHAPTERS_DIR}/${chapter}/views/${name}.png)
    add_test(NAME golden/${chapter}/${name}
             COMMAND golden_check ${args} --out ${TEST_OUTPUT}/golden/${chapter})
    set_tests_properties(golden/${chapter}/${name} PROPERTIES LABELS "${chapter};golden")
    # A view whose answer OpenGL leaves to the implementation (mip-level selection) is named
    # with the reason in its chapter.json's "softpipe_excluded" and gets no softpipe test.
    if(NOT name IN_LIST SHADELAB_DECLARED_${chapter}_SOFTPIPE_EXCLUDED)
      add_test(NAME softpipe/${chapter}/${name}
               COMMAND golden_check ${args} --out ${TEST_OUTPUT}/softpipe/${chapter})
      set_tests_properties(softpipe/${chapter}/${name} PROPERTIES LABELS "${chapter};softpipe"
                           ENVIRONMENT "GALLIUM_DRIVER=softpipe")
    endif()
  endforeach()
  # A float render of the chapter's default view: no NaN or Inf anywhere (label smoke, which the
  # sanitizer preset also runs).
  add_test(NAME smoke/${chapter}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${chapter}> -DIMAGE_CHECK=$<TARGET_FILE:image_check>
                   -DOUT=${TEST_OUTPUT}/smoke/${chapter}.pfm -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_render.cmake)
  set_tests_properties(smoke/${chapter} PROPERTIES LABELS "${chapter};smoke")
  # The window path under Xvfb: a few frames, the later ones shown from the scene's image
  # (common/app/window_scene.hpp), must show right of the sidebar what --render draws. Each
  # starts an X server and a window (about 11 s at load 11): the fast loop keeps the first two
  # chapters (a plain view, a split one), the others run with the slow preset (label stress).
  if(XVFB_RUN)
    add_test(NAME window/${chapter}
             COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DEXE=$<TARGET_FILE:${chapter}>
                     -DIMAGE_CHECK=$<TARGET_FILE:image_check> -DOUT=${TEST_OUTPUT}/window/${chapter}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/window_test.cmake)
    list(FIND chapters ${chapter} position)
    set(window_labels "${chapter};window")
    if(position GREATER 1)
      list(APPEND window_labels stress)
    endif()
    set_tests_properties(window/${chapter} PROPERTIES LABELS "${window_labels}")
  endif()
  # Views named edge_cases*.json hold the inputs where the formulas are undefined unless guarded
  # (shininess 0, a light on the surface, range 0, ...): their float renders must be finite too.
  file(GLOB edge_views CONFIGURE_DEPENDS ${SHADELAB_CHAPTERS_DIR}/${chapter}/views/edge_cases*.json)
  foreach(view IN LISTS edge_views)
    get_filename_component(name ${view} NAME_WE)
    add_test(NAME smoke/${chapter}/${name}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${chapter}> -DVIEW=${view}
                     -DIMAGE_CHECK=$<TARGET_FILE:image_check>
                     -DOUT=${TEST_OUTPUT}/smoke/${chapter}/${name}.pfm
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_render.cmake)
    set_tests_properties(smoke/${chapter}/${name} PROPERTIES LABELS "${chapter};smoke")
  endforeach()
  # Every view again with clamp() letting NaN and Inf through (the grader renders students'
  # work the same way: grader/grading.cpp, kNanThroughClamp). A finite image proves that
  # the solution's values are finite where they are made and that no clamp hides a NaN: clamp
  # of NaN is undefined (llvmpipe gives 0, another GPU may not).
  file(GLOB all_views CONFIGURE_DEPENDS ${SHADELAB_CHAPTERS_DIR}/${chapter}/views/*.json)
  set(nan_through_clamp "clamp(x, low, high) (any(isnan(vec3(x))) || any(isinf(vec3(x))) ? (x) : min(max((x), (low)), (high)))")
  foreach(view IN LISTS all_views)
    get_filename_component(name ${view} NAME_WE)
    add_test(NAME nan-through-clamp/${chapter}/${name}
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${chapter}> -DVIEW=${view}
                     -DIMAGE_CHECK=$<TARGET_FILE:image_check> -DSIZE=256x256
                     -DOUT=${TEST_OUTPUT}/nan-through-clamp/${chapter}/${name}.pfm
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_render.cmake)
    set_tests_properties(nan-through-clamp/${chapter}/${name} PROPERTIES
                         LABELS "${chapter};nan-through-clamp"
                         ENVIRONMENT "SHADELAB_SHADER_DEFINES=${nan_through_clamp}")
  endforeach()
endforeach()

# A model dropped onto the window for real (label window): tests/xdnd_drop.c, an X client built
# only for this test, speaks the XDND protocol to a chapter's GLFW window under Xvfb, as a file
# manager would; the program must load the model as one object per material, and live on. The
# first chapter and the last: a lesson's setup() runs again on a drop (chapter 01's appends the
# meshes it builds), and the last chapter reads the most of a material. An X server, a window
# and a model loaded in it take 7 s each: the slow preset (label stress) runs them, the fast
# loop window/01 and window/02 for the window path.
find_package(X11)
if(XVFB_RUN AND X11_FOUND)
  add_executable(xdnd_drop xdnd_drop.c)
  target_link_libraries(xdnd_drop PRIVATE X11::X11)
  target_compile_definitions(xdnd_drop PRIVATE _POSIX_C_SOURCE=200809L)
  list(GET chapters 0 first_chapter)
  list(GET chapters -1 last_chapter)
  foreach(chapter IN LISTS first_chapter last_chapter)
    add_test(NAME window/drop/${chapter}
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1600x24"
                     ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/window_drop_check.py
                     --exe $<TARGET_FILE:${chapter}> --dropper $<TARGET_FILE:xdnd_drop>
                     --out ${TEST_OUTPUT}/window/drop/${chapter})
    set_tests_properties(window/drop/${chapter} PROPERTIES LABELS "${chapter};window;stress"
                                                           TIMEOUT 120)
  endforeach()
endif()

# --- one-step-wrong shaders must fail the comparison ---------------------------------------------
# Each chapter's chapter.json lists its known mistakes; those with "golden": {"TEST": "VIEW"}
# replace one exact piece of a shader (it must occur exactly once, so a mutation cannot silently
# stop applying) and must FAIL against VIEW's golden. If one of these passes, the metric is too
# loose. The same list feeds the grader's mutation suite (entries with "grader": true).
# find and replace go as --find=TEXT so that a ";" in them survives CMake; a replace must not be
# empty (CLI11 would take the next argument for its value; the schema refuses one).
foreach(chapter IN LISTS chapters)
  set(dir ${SHADELAB_CHAPTERS_DIR}/${chapter})
  foreach(name IN LISTS SHADELAB_DECLARED_${chapter}_MISMATCH_TESTS)
    set(declared SHADELAB_DECLARED_${chapter}_MISMATCH_${name})
    set(view ${${declared}_VIEW})
    add_test(NAME mismatch/${chapter}/${name}
             COMMAND golden_check --exe $<TARGET_FILE:${chapter}> --chapter-dir ${dir}
                     --view ${dir}/views/${view}.json --golden ${dir}/views/${view}.png
                     --out ${TEST_OUTPUT}/mismatch/${chapter}/${name} --mutate ${${declared}_FILE}
                     "--find=${${declared}_FIND}" "--replace=${${declared}_REPLACE}"
                     --expect-mismatch)
    set_tests_properties(mismatch/${chapter}/${name} PROPERTIES LABELS "${chapter};mismatch")
  endforeach()
endforeach()

# --- formulas: a chapter's functions on inputs worked out by hand (chapter.json "formulas") ------
add_executable(formula_check formula_check.cpp)
target_link_libraries(formula_check PRIVATE shadelab_reference shadelab_warnings)
foreach(chapter IN LISTS chapters)
  if(NOT SHADELAB_DECLARED_${chapter}_HAS_FORMULAS)
    continue()
  endif()
  add_test(NAME formulas/${chapter}
           COMMAND formula_check --exe $<TARGET_FILE:${chapter}> --chapters-dir ${SHADELAB_CHAPTERS_DIR}
                   --out ${TEST_OUTPUT}/formulas --probes ${CMAKE_BINARY_DIR}/probes)
  set_tests_properties(formulas/${chapter} PROPERTIES LABELS "${chapter};formulas")
endforeach()

# --- bad input: a clear one-line message and the documented exit code ----------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/errors.cmake)

# --- the book: it builds and its checks pass, broken pages fail it, Chromium renders it ---------
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(BOOK_OUT ${CMAKE_BINARY_DIR}/book)
add_test(NAME book/build
         COMMAND ${SHADELAB_GLAD_PYTHON} ${PROJECT_SOURCE_DIR}/book/build_book.py
                 --source-root ${PROJECT_SOURCE_DIR} --bin ${CMAKE_BINARY_DIR}/bin
                 --out ${BOOK_OUT})
set_tests_properties(book/build PROPERTIES LABELS "book" FIXTURES_SETUP book_site)
add_test(NAME book/missing_region
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/book_check.py missing-region
                 --source-root ${PROJECT_SOURCE_DIR} --bin ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(book/missing_region PROPERTIES LABELS "book")
# A page that would render wrong fails the build: maths pandoc cannot convert (\Bigl), a wrapped
# line read as a list starting at 1000, maths closed after a space (raw dollars in the page), an
# exercise's answer shown before the exercise; and so
# does one whose figures the bench's CSV does not support: a number typed beside a figure from
# the data, a time typed in, a claim the data contradicts, a {{bench}} that matches no row; and
# a {{computed}} figure its program does not print, or a number typed beside one.
foreach(kind bigl stray-number answer typed-figure typed-time false-claim no-row no-key
             typed-computed open-dollar)
  add_test(NAME book/broken_page_${kind}
           COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/book_check.py broken-page
                   ${kind} --source-root ${PROJECT_SOURCE_DIR} --bin ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(book/broken_page_${kind} PROPERTIES LABELS "book")
endforeach()
add_test(NAME book/chromium
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/book_check.py chromium
                 --site ${BOOK_OUT})
set_tests_properties(book/chromium PROPERTIES LABELS "book" FIXTURES_REQUIRED book_site
                     SKIP_RETURN_CODE 77)

# --- accuracy against the double-precision CPU reference (reference/) -------------------
# Every golden view, rendered by its chapter and by the reference; the bounds per chapter are
# measured and justified in tests/README.md ("Accuracy against the reference").
add_executable(reference_check reference_check.cpp)
target_link_libraries(reference_check PRIVATE shadelab_reference shadelab_warnings)
set_target_properties(reference_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(${CMAKE_CURRENT_SOURCE_DIR}/reference_bounds.cmake)

# Numerical stress cases through the chapters against the reference (label stress).
add_executable(reference_stress reference_stress.cpp)
target_link_libraries(reference_stress PRIVATE doctest_main shadelab_reference shadelab_warnings)
# It runs chapter programs by name from the build's bin/ (every chapter's program is built there).
target_compile_definitions(reference_stress PRIVATE
  SHADELAB_BIN_DIR="${CMAKE_BINARY_DIR}/bin" SHADELAB_STRESS_OUT="${TEST_OUTPUT}/stress")
shadelab_doctest_cases(reference_stress LABELS stress reference)

# --- the framework's layers include one way only (common/CMakeLists.txt) ------------------------
add_test(NAME framework/layers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DLAYERS=${SHADELAB_LAYERS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_check.cmake)
set_tests_properties(framework/layers PROPERTIES LABELS "framework")
add_test(NAME framework/driver_presets
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/driver_presets_check.cmake)
set_tests_properties(framework/driver_presets PROPERTIES LABELS "framework")
add_test(NAME framework/slow_headers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/slow_headers_check.cmake)
set_tests_properties(framework/slow_headers PROPERTIES LABELS "framework")

# --- a chapter is one folder: a copy under a new number is found everywhere (label extension,
# slow: it builds a copy of the tree; ./shadelab test extension), and a chapter without its
# equations declaration fails to configure with a message that names the file ----------------
add_test(NAME extension/copied_chapter
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/new_chapter_check.py copy
                 --source-root ${PROJECT_SOURCE_DIR} --bin ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(extension/copied_chapter PROPERTIES LABELS "extension" TIMEOUT 1800
                     RUN_SERIAL TRUE)
add_test(NAME framework/undeclared_equations
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/new_chapter_check.py undeclared
                 --source-root ${PROJECT_SOURCE_DIR})
# It copies the tree and configures the copy (5 s): with the copied chapter, in the extension
# preset.
set_tests_properties(framework/undeclared_equations PROPERTIES LABELS "framework;extension")

# --- no file knows a later chapter: chapter NN's files name no chapter after NN, the framework's
# none (issue 21); the self-test plants mentions to show that the check finds them -------------
add_test(NAME framework/later_chapters
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/later_chapter_check.py
                 --root ${PROJECT_SOURCE_DIR})
add_test(NAME framework/later_chapters_self_test
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/later_chapter_check.py
                 --self-test)
set_tests_properties(framework/later_chapters framework/later_chapters_self_test
                     PROPERTIES LABELS "framework")

# --- the committed textures are what their generator makes (assets/textures/README.md) ----------
add_test(NAME framework/textures
         COMMAND ${SHADELAB_GLAD_PYTHON} ${PROJECT_SOURCE_DIR}/assets/textures/make_textures.py
                 --check)
set_tests_properties(framework/textures PROPERTIES LABELS "framework")

# --- a view's own image files as maps: decoded by role (sRGB colour) or as the view says, and the
# missing, non-image and too-large files refused by name (the parsing: unit/map_file_test.cpp) -
add_test(NAME framework/map_files
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/map_files_check.py
                 --exe ${CMAKE_BINARY_DIR}/bin/11_textures_and_gamma)
set_tests_properties(framework/map_files PROPERTIES LABELS "framework;11_textures_and_gamma")

# --- models no one here wrote: every OBJ file of Debian's assimp-testmodels (with .mtl files and
# textures) renders or is refused naming the file, in 02, 11 and 12; slow (label stress: 90 s on
# 2 cores), skipped with a message when the package is missing ----------------------------------
add_test(NAME stress/obj_corpus
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/obj_corpus_check.py
                 --bin ${CMAKE_BINARY_DIR}/bin
                 --chapters 02_smooth_normals 11_textures_and_gamma 12_cook_torrance)
set_tests_properties(stress/obj_corpus PROPERTIES LABELS "stress" TIMEOUT 600
                     SKIP_RETURN_CODE 77)

# --- a course copy: the tests of an exercise still as handed out wait for it --------------------
# Last: the gate needs every chapter's tests (cmake/CourseCopy.cmake, tests/course_gate/).
shadelab_record_chapter_tests()
add_subdirectory(course_gate)
