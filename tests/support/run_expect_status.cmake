# Runs `GUSTWB run WORKFLOW --output OUTPUT --force`, prints what it printed, and fails unless it
# exited with EXPECTED_STATUS (ctest's PASS_REGULAR_EXPRESSION alone ignores the exit status).
execute_process(COMMAND ${GUSTWB} run ${WORKFLOW} --output ${OUTPUT} --force
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT status EQUAL EXPECTED_STATUS)
  message(FATAL_ERROR "gustwb exited ${status}, expected ${EXPECTED_STATUS}")
endif()
