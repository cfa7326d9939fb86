add_executable(wns-sensor-gateway main.cpp device_input.cpp)
target_link_libraries(wns-sensor-gateway PRIVATE wns_gateway wns_dds wns_io wns_pdr wns_service wns_warnings)
