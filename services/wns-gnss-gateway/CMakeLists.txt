find_package(Boost 1.74 REQUIRED COMPONENTS system)
# The inputs (RINEX files, UBX files and streams) to epochs, apart so that tests can feed them.
add_library(wns_gnss_gateway_inputs STATIC rinex_input.cpp ubx_input.cpp)
target_include_directories(wns_gnss_gateway_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wns_gnss_gateway_inputs PUBLIC wns_gnss wns_service wns_nav Boost::headers Boost::system
  PRIVATE wns_warnings)
add_executable(wns-gnss-gateway main.cpp)
target_link_libraries(wns-gnss-gateway PRIVATE wns_gnss_gateway_inputs wns_gateway wns_dds wns_gnss wns_service
  wns_warnings)
