# Runs `GUSTWB run WORKFLOW --output OUTPUT --force [--set SET]`, prints what it printed, and fails
# unless it exited with EXPECTED_STATUS (ctest's PASS_REGULAR_EXPRESSION alone ignores the exit
# status).
set(extra)
if(DEFINED SET)
  set(extra --set ${SET})
endif()
execute_process(COMMAND ${GUSTWB} run ${WORKFLOW} --output ${OUTPUT} --force ${extra}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT status EQUAL EXPECTED_STATUS)
  message(FATAL_ERROR "gustwb exited ${status}, expected ${EXPECTED_STATUS}")
endif()
