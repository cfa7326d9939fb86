add_executable(wns-sensor-gateway main.cpp)
target_link_libraries(wns-sensor-gateway PRIVATE wns_gateway wns_dds wns_service wns_warnings)
