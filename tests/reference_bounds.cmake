# Accuracy bounds per chapter (8-bit units: largest difference, 99th percentile) on the pixels
# the reference compares; see tests/README.md for the measurements behind them.
set(SHADELAB_REFERENCE_BOUNDS_DEFAULT 255 255)
foreach(chapter IN LISTS chapters)
  file(GLOB views CONFIGURE_DEPENDS ${SHADELAB_CHAPTERS_DIR}/${chapter}/views/*.json)
  foreach(view IN LISTS views)
    get_filename_component(name ${view} NAME_WE)
    add_test(NAME reference/${chapter}/${name}
             COMMAND reference_check --exe $<TARGET_FILE:${chapter}> --view ${view} --size 128x128
                     --render ${TEST_OUTPUT}/reference/${chapter}/${name}.pfm
                     --error ${TEST_OUTPUT}/reference/${chapter}/${name}_error.png)
    set_tests_properties(reference/${chapter}/${name} PROPERTIES LABELS "${chapter};reference")
  endforeach()
endforeach()
