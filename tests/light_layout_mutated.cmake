# Shows that light_layout_check can fail: runs it on a copy of light_block.glsl with FIND
# replaced by REPLACE (the padding field removed, say), and passes only if the check then FAILS
# and says why. A check that passes on a broken layout would prove nothing.
# -DCHECK=light_layout_check -DBLOCK=light_block.glsl -DSHADERS=common/shaders -DOUT=dir
#  -DFIND=exact text (once) -DREPLACE=its replacement, may be empty -DEXPECT=text the failure prints
# A ";" would split the test's command line into two arguments: the caller writes <semicolon>.
string(REPLACE "<semicolon>" ";" FIND "${FIND}")
string(REPLACE "<semicolon>" ";" REPLACE "${REPLACE}")
file(READ ${BLOCK} text)
string(FIND "${text}" "${FIND}" at)
string(FIND "${text}" "${FIND}" last REVERSE)
if(at EQUAL -1 OR NOT at EQUAL last)
  message(FATAL_ERROR "'${FIND}' must occur exactly once in ${BLOCK}; update the test")
endif()
string(REPLACE "${FIND}" "${REPLACE}" mutated "${text}")
file(MAKE_DIRECTORY ${OUT})
get_filename_component(name ${BLOCK} NAME)
file(WRITE ${OUT}/${name} "${mutated}")
execute_process(COMMAND ${CHECK} ${OUT}/${name} ${SHADERS} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the layout check passed with '${FIND}' -> '${REPLACE}':\n${out}${err}")
endif()
string(FIND "${err}" "${EXPECT}" said)
if(said EQUAL -1)
  message(FATAL_ERROR "the layout check failed, but not with '${EXPECT}':\n${err}")
endif()
message(STATUS "failed as it should:\n${err}")
