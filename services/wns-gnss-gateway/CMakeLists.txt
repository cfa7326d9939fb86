add_executable(wns-gnss-gateway main.cpp rinex_input.cpp)
target_link_libraries(wns-gnss-gateway PRIVATE wns_gateway wns_dds wns_gnss wns_service wns_warnings)
