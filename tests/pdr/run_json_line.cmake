# Runs wns-pdr --json and checks stdout is exactly one wns-pdr/1 JSON line.
execute_process(COMMAND ${EXE} --input ${INPUT} --format ${FORMAT} --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "wns-pdr failed (${rc}): ${err}")
endif()
set(number "[0-9]+(\\.[0-9]+)?")
if(NOT out MATCHES "^{\"format\": \"wns-pdr/1\", \"steps\": [0-9]+, \"distance_m\": ${number}, \"mean_step_length_m\": ${number}, \"duration_s\": ${number}}\n$")
  message(FATAL_ERROR "not one wns-pdr/1 line: '${out}'")
endif()
