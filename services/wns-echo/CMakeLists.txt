add_executable(wns-echo main.cpp)
target_link_libraries(wns-echo PRIVATE wns_dds wns_service wns_warnings)
