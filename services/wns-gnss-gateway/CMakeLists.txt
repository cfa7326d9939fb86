add_executable(wns-gnss-gateway main.cpp)
target_link_libraries(wns-gnss-gateway PRIVATE wns_gateway wns_dds wns_service wns_warnings)
