# Every offline tool given an input with nothing usable: exit status 5 and the file named.
foreach(tool wns-pdr wns-pdr-train wns-gnss wns-fuse wns-sim wns-export wns-replay wns-info)
  add_test(NAME tools.bad_input.${tool}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh ${CMAKE_BINARY_DIR}/bin ${tool})
  set_tests_properties(tools.bad_input.${tool} PROPERTIES TIMEOUT 120 LABELS tools)
endforeach()
