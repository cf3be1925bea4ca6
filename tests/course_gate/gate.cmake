# Read by ctest when it starts, in a course copy only (tests/course_gate/CMakeLists.txt sets the
# SHADELAB_GATE_* variables). An exercise is not done while one of its files in exercise/ is
# still, byte for byte, the starter the export handed out (course.json "starters": chapter ->
# file -> SHA-256). A chapter whose own exercise, or an earlier one it builds on, is not done
# cannot pass its tests yet: they are disabled, and one test per such exercise, named
# "exercise NN not done yet" ("not released yet" after the release), is reported as skipped
# with what it holds back. A file the student changed is tested as ever, right or wrong.
# ctest reads this with no policies set: IN_LIST and the rest need those of 3.20.
cmake_policy(VERSION 3.20)
file(READ "${SHADELAB_GATE_COURSE_JSON}" course)
string(JSON starters ERROR_VARIABLE no_starters GET "${course}" starters)
if(no_starters)
  message(WARNING "${SHADELAB_GATE_COURSE_JSON} has no \"starters\" (an older export wrote it): "
                  "every test runs, also those of exercises not done yet; export the course "
                  "again with this tree's grader/course_export.py")
  return()
endif()

function(json_members out json)  # the keys of the object `json`, in order
  string(JSON count LENGTH "${json}")
  set(keys)
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(at RANGE ${last})
      string(JSON key MEMBER "${json}" ${at})
      list(APPEND keys "${key}")
    endforeach()
  endif()
  set(${out} ${keys} PARENT_SCOPE)
endfunction()

string(JSON released_json GET "${course}" released)
string(JSON count LENGTH "${released_json}")
set(released)
if(count GREATER 0)
  math(EXPR last "${count} - 1")
  foreach(at RANGE ${last})
    string(JSON chapter GET "${released_json}" ${at})
    list(APPEND released ${chapter})
  endforeach()
endif()

# The exercises not done yet, each with its files that are still the starter.
set(not_done)
json_members(stripped "${starters}")
foreach(chapter IN LISTS stripped)
  string(JSON files GET "${starters}" ${chapter})
  json_members(names "${files}")
  set(untouched_${chapter})
  foreach(name IN LISTS names)
    string(JSON handed_out GET "${files}" ${name})
    set(path "${SHADELAB_GATE_CHAPTERS_DIR}/${chapter}/exercise/${name}")
    if(EXISTS "${path}")
      file(SHA256 "${path}" now)
      if(now STREQUAL handed_out)
        list(APPEND untouched_${chapter} "chapters/${chapter}/exercise/${name}")
      endif()
    endif()
  endforeach()
  if(untouched_${chapter})
    list(APPEND not_done ${chapter})
  endif()
endforeach()

# Each chapter's tests held back: those declared with its label, and its unit tests (doctest
# lists them by suite, the chapter's name, as the suite became their label).
foreach(chapter IN LISTS SHADELAB_GATE_CHAPTERS)
  set(waits)
  foreach(needed IN LISTS SHADELAB_GATE_BUILT_ON_${chapter} chapter)
    if(needed IN_LIST not_done)
      list(APPEND waits ${needed})
    endif()
  endforeach()
  if(NOT waits)
    continue()
  endif()
  set(held ${SHADELAB_GATE_TESTS_${chapter}})
  if(EXISTS "${SHADELAB_GATE_UNIT_TESTS}")
    execute_process(COMMAND "${SHADELAB_GATE_UNIT_TESTS}" --test-suite=${chapter}
                            --list-test-cases
                    OUTPUT_VARIABLE listing RESULT_VARIABLE listed)
    if(listed EQUAL 0)
      # A case's name may hold a semicolon (cmake/DoctestCasesAdd.cmake adds it whole): it is
      # a token while the names are a list, and a semicolon again when its test is disabled.
      string(REPLACE ";" "<semicolon>" listing "${listing}")
      string(REPLACE "\n" ";" listing "${listing}")
      foreach(line IN LISTS listing)
        if(line STREQUAL "" OR line MATCHES "^===+$" OR line MATCHES "^\\[doctest\\] ")
          continue()
        endif()
        list(APPEND held "${line}")
      endforeach()
    endif()
  endif()
  list(LENGTH held count)
  if(count EQUAL 0)
    continue()
  endif()
  foreach(test IN LISTS held)
    string(REPLACE "<semicolon>" ";" test "${test}")
    set_tests_properties("${test}" PROPERTIES DISABLED TRUE)
  endforeach()
  foreach(needed IN LISTS waits)
    list(APPEND held_chapters_${needed} ${chapter})
  endforeach()
endforeach()

foreach(chapter IN LISTS not_done)
  if(NOT held_chapters_${chapter})
    continue()
  endif()
  string(SUBSTRING ${chapter} 0 2 number)
  if(chapter IN_LIST released)
    set(state "not done yet")
  else()
    set(state "not released yet")
  endif()
  list(LENGTH untouched_${chapter} count)
  list(JOIN untouched_${chapter} ", " files)
  list(JOIN held_chapters_${chapter} ", " chapters)
  if(count EQUAL 1)
    set(files "${files} is still the starter")
  else()
    set(files "${files} are still the starters")
  endif()
  set(name "exercise ${number} ${state}")
  add_test("${name}" "${SHADELAB_GATE_CMAKE}" -E echo
           "${name}: ${files} as handed out. The tests of ${chapters} wait"
           "for it (listed as Disabled) and run once you have edited it.")
  set_tests_properties("${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "not (done|released) yet"
                       LABELS "${chapter};course")
endforeach()
