# Data.PlumeGenerator: pss-generate-plume writes the grid that Data/plume.vdb holds.
execute_process(COMMAND "${GENERATOR}" "${OUT}" RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "pss-generate-plume failed (${rc}):\n${log}\n${err}")
endif ()
message(STATUS "${log}")
execute_process(COMMAND "${READER_TEST}" --same "${OUT}" "${COMMITTED}" RESULT_VARIABLE rc
  OUTPUT_VARIABLE log ERROR_VARIABLE err)
message(STATUS "${log}${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "the generated plume differs from ${COMMITTED}: regenerate it and say why")
endif ()
