find_package(Boost 1.74 REQUIRED COMPONENTS system)
add_executable(wns-gnss-gateway main.cpp rinex_input.cpp ubx_input.cpp)
target_link_libraries(wns-gnss-gateway PRIVATE wns_gateway wns_dds wns_gnss wns_service Boost::headers Boost::system
  wns_warnings)
