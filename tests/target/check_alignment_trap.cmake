# The simulator stops a program on a misaligned access (as the SH2A's address error
# would): the aligned run must exit 0, the misaligned one must die with a bus error.
# Inputs: RUN, PROBE.
execute_process(COMMAND ${RUN} ${PROBE} RESULT_VARIABLE aligned_rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT aligned_rc EQUAL 0)
    message(FATAL_ERROR "aligned load failed (${aligned_rc}):\n${out}${err}")
endif()
execute_process(COMMAND ${RUN} ${PROBE} misaligned RESULT_VARIABLE bad_rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(bad_rc EQUAL 0 OR NOT "${out}${err}" MATCHES "Bus error")
    message(FATAL_ERROR "a misaligned load was not trapped (exit ${bad_rc}):\n${out}${err}")
endif()
message("aligned load: exit 0; misaligned load: exit ${bad_rc}, bus error")
