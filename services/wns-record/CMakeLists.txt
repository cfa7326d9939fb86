# wns-record. Its file side (channels, rotation, the session's state) is a
# library of its own, which the recording tests and tests/export also use.
add_library(wns_record_files STATIC recorder.cpp session.cpp take_queue.cpp reader_drain.cpp)
target_include_directories(wns_record_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wns_record_files PUBLIC wns_dds wns_mcap PRIVATE wns_idl wns_service wns_warnings)

add_executable(wns-record main.cpp)
target_link_libraries(wns-record PRIVATE wns_record_files wns_mcap wns_dds wns_service wns_warnings)
