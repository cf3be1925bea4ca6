# The window path: under Xvfb, run a few frames with the sidebar, save a screenshot, and check
# that right of the sidebar (340 pixels at 100% scale, kPanelWidth) it shows exactly what the
# offscreen render of the same view at the scene area's size shows: the sidebar covers nothing.
# The top 32 rows are left out, where a side-by-side view's labels (app.cpp's label_split, 8
# pixels down, one line of text) cover the scene.
file(MAKE_DIRECTORY ${OUT})
set(shot ${OUT}/window.png)
set(reference ${OUT}/offscreen.png)
file(REMOVE ${shot})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
                        ${EXE} --size 1280x720 --frames 5 --screenshot ${shot}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0 OR NOT EXISTS ${shot})
  message(FATAL_ERROR "the window run failed (exit ${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${EXE} --size 940x720 --render ${reference} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the offscreen reference render failed (exit ${rc})")
endif()
execute_process(COMMAND ${IMAGE_CHECK} region ${shot} ${reference} 340 --below 32
                RESULT_VARIABLE rc
                OUTPUT_VARIABLE checked)
message(STATUS "${checked}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the window does not show the offscreen image right of the sidebar: ${checked}")
endif()
