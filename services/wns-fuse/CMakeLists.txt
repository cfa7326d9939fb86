# wns-fuse: the WNS/GPS tightly coupled filter offline over a UBX log and an IMU log,
# by the daemons' own code (common/gnss log_epochs, wns_pdr_io, common/fusion).
add_library(wns_fuse_core STATIC fuse_run.cpp)
target_include_directories(wns_fuse_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wns_fuse_core PUBLIC wns_fusion wns_gnss wns_pdr wns_pdr_io wns_nav PRIVATE wns_warnings)

# The command line (fuse_options.cpp) belongs to the tool alone.
add_executable(wns-fuse wns_fuse_main.cpp fuse_options.cpp)
target_link_libraries(wns-fuse PRIVATE wns_fuse_core wns_service wns_warnings)
