# Runs wns-pdr on a file with bad lines; checks it names them and still answers.
execute_process(COMMAND ${EXE} --input ${INPUT} --format generic --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "wns-pdr failed (${rc}): ${err}")
endif()
foreach(expected "bad_lines.csv:5: field 'zero' is not a number"
                 "bad_lines.csv:6: non-finite value, sample dropped"
                 "bad_lines.csv:7: duplicated timestamp, sample dropped"
                 "bad_lines.csv:8: backwards timestamp, sample dropped"
                 "bad_lines.csv:10: expected 4 or 7 numbers, got 6"
                 "bad_lines.csv:11: saturated sensor, sample dropped")
  string(FIND "${err}" "${expected}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "missing message '${expected}' in:\n${err}")
  endif()
endforeach()
if(NOT out MATCHES "^\\{\"format\": \"wns-pdr/1\", \"steps\": 0,")
  message(FATAL_ERROR "unexpected output: ${out}")
endif()
