# Renders a chapter's default view to a float image and checks that no pixel is NaN or Inf.
execute_process(COMMAND ${EXE} --render ${OUT} --size 128x128 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "render failed (exit ${rc})")
endif()
execute_process(COMMAND ${IMAGE_CHECK} finite ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the float image holds NaN or Inf")
endif()
