# Accuracy against the double-precision reference: every golden view of every chapter, rendered
# by the chapter (128x128, float target) and by reference/, compared on the interior pixels the
# reference covers (see reference/error_metrics.hpp). Each chapter declares its bounds in its
# chapter.json ("reference": "bounds" for every view, "views" for a view of its own, "excluded"
# for a view with no exact answer, each with why); the measurements are in tests/README.md.
# A chapter's reference_views/ holds views for this test alone (no golden, not graded): what no
# view of its own shows, such as chapter 12's maps from image files.
# The values come from chapters/chapter_declaration.py (cmake/ChapterDeclarations.cmake): a
# chapter without bounds is a configure error there, never another's bounds.
foreach(chapter IN LISTS chapters)
  set(dir ${SHADELAB_CHAPTERS_DIR}/${chapter})
  set(declared SHADELAB_DECLARED_${chapter})
  file(GLOB views CONFIGURE_DEPENDS ${dir}/views/*.json ${dir}/reference_views/*.json)
  foreach(view IN LISTS views)
    get_filename_component(name ${view} NAME_WE)
    if(name IN_LIST ${declared}_REFERENCE_EXCLUDED)
      continue()
    endif()
    if(name IN_LIST ${declared}_OWN_BOUNDS)
      set(bounds ${${declared}_BOUNDS_${name}})
    else()
      set(bounds ${${declared}_BOUNDS})
    endif()
    list(GET bounds 0 max_bound)
    list(GET bounds 1 p99_bound)
    add_test(NAME reference/${chapter}/${name}
             COMMAND reference_check --exe $<TARGET_FILE:${chapter}> --view ${view} --size 128x128
                     --max-8bit ${max_bound} --p99-8bit ${p99_bound}
                     --render ${TEST_OUTPUT}/reference/${chapter}/${name}.pfm
                     --error ${TEST_OUTPUT}/reference/${chapter}/${name}_error.png)
    set_tests_properties(reference/${chapter}/${name} PROPERTIES LABELS "${chapter};reference")
  endforeach()
endforeach()
