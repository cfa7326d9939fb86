# wns-gnss: single point positioning from receiver files, RTKLIB .pos output.
add_executable(wns-gnss src/wns_gnss_main.cpp src/cli_options.cpp src/inputs.cpp)
target_include_directories(wns-gnss PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wns-gnss PRIVATE wns_gnss wns_service wns_warnings)
add_subdirectory(${CMAKE_SOURCE_DIR}/services/wns-fuse ${CMAKE_BINARY_DIR}/services/wns-fuse)
