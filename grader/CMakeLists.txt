# The grader (./shadelab grade): renders each view with the solution and with a submission, in
# child processes with limits, and compares them with the golden-test metric.
add_executable(shadelab_grade grade_main.cpp grading.cpp reports.cpp sandbox.cpp staging.cpp
                              batch.cpp feedback.cpp mistakes.cpp cleanup.cpp formulas.cpp
                              reference_cache.cpp)
target_link_libraries(shadelab_grade PRIVATE shadelab_common shadelab_chapter_declaration
                                             shadelab_warnings)
target_compile_definitions(shadelab_grade PRIVATE
  SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SHADELAB_BINARY_DIR="${CMAKE_BINARY_DIR}")
set_target_properties(shadelab_grade PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every exercise's starter is made from its solution's markers (tools/starters.py): the committed
# starters must be the ones it makes, and its check must fail where it should (starters_test.py).
# Not in a course copy (cmake/CourseCopy.cmake): there the solutions are the student's files.
if(NOT SHADELAB_COURSE_COPY)
  add_test(NAME exercises/starters_made_from_solutions
           COMMAND ${SHADELAB_GLAD_PYTHON} ${PROJECT_SOURCE_DIR}/tools/starters.py --check)
  add_test(NAME exercises/starters_check_fails
           COMMAND ${SHADELAB_GLAD_PYTHON} ${PROJECT_SOURCE_DIR}/tools/starters_test.py)
  set_tests_properties(exercises/starters_made_from_solutions exercises/starters_check_fails
                       PROPERTIES LABELS "exercises")
endif()

# Every mistake a chapter's book page or exercise README names is a grader mutation of that
# chapter, marked by its key, and every key is named (mistake_catalogue.py; in a course copy the
# stripped chapters are left out); and the check fails where it should.
add_test(NAME exercises/mistake_catalogue
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mistake_catalogue.py
                 --root ${PROJECT_SOURCE_DIR})
add_test(NAME exercises/mistake_catalogue_check_fails
         COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mistake_catalogue.py
                 --root ${PROJECT_SOURCE_DIR} --self-test)
set_tests_properties(exercises/mistake_catalogue exercises/mistake_catalogue_check_fails
                     PROPERTIES LABELS "exercises")

# Tests of the grader (label grader; slow, since they compile submissions: not in the default
# test preset, run by ./shadelab test grader and by CI).
foreach(check solutions starters formulas failures empty isolation mutations batch gradescope
              references classroom halves09 course course_complete course_tests)
  add_test(NAME grader/${check}
           COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/grader_tests.py
                   $<TARGET_FILE:shadelab_grade> ${check})
  set_tests_properties(grader/${check} PROPERTIES LABELS "grader" TIMEOUT 1800 RUN_SERIAL TRUE)
endforeach()
# The mutation suite grades every known mistake with hints on, which renders (and, in C++, builds)
# every mistake once: 36 min 39 s on 2 cores at load 11-13, over the others' limit.
set_tests_properties(grader/mutations PROPERTIES TIMEOUT 3600)

# The grader attacked (label grader-security): one test per attack or fault, each a real grading
# run, found by name (def attack_NAME) in security_tests.py and the attacks_*.py modules beside it.
file(GLOB attack_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/attacks_*.py)
list(PREPEND attack_files ${CMAKE_CURRENT_SOURCE_DIR}/security_tests.py)
set(attack_lines)
foreach(file IN LISTS attack_files)
  file(STRINGS ${file} lines REGEX "^def attack_")
  list(APPEND attack_lines ${lines})
  # A new attack is a new test: the build re-runs CMake when the file changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
foreach(line IN LISTS attack_lines)
  string(REGEX REPLACE "^def attack_([a-z0-9_]+).*" "\\1" attack "${line}")
  add_test(NAME grader-security/${attack}
           COMMAND ${SHADELAB_GLAD_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/security_tests.py
                   $<TARGET_FILE:shadelab_grade> ${attack})
  # Attacks may run side by side: each grades in folders of its own, as a uid of its own.
  set_tests_properties(grader-security/${attack} PROPERTIES
                       LABELS "grader;grader-security" TIMEOUT 600 SKIP_RETURN_CODE 77)
endforeach()
