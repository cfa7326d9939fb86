# wns-gnss: single point positioning from receiver files, RTKLIB .pos output.
add_executable(wns-gnss wns_gnss_main.cpp cli_options.cpp inputs.cpp)
target_link_libraries(wns-gnss PRIVATE wns_gnss wns_service wns_warnings)
