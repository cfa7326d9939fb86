# Input transports of the sensor gateway: delimited Protobuf ImuBatch frames
# over serial, UDP and TCP, and CSV replay, on one Boost.Asio io_context.
# No DDS here: services/wns-sensor-gateway wires these to its writers.
find_package(Protobuf REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)

# Generated at build time from the wire contract; never edited by hand.
set(proto_file ${CMAKE_CURRENT_SOURCE_DIR}/../../idl/wearable_imu.proto)
get_filename_component(proto_dir ${proto_file} DIRECTORY)
set(proto_out ${CMAKE_CURRENT_BINARY_DIR}/proto)
add_custom_command(
  OUTPUT ${proto_out}/wearable_imu.pb.cc ${proto_out}/wearable_imu.pb.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${proto_out}
  COMMAND protobuf::protoc --cpp_out=${proto_out} -I ${proto_dir} ${proto_file}
  DEPENDS ${proto_file} protobuf::protoc
  COMMENT "protoc wearable_imu.proto"
  VERBATIM)

# The generated message types, for code (and tests) that build raw ImuBatch
# messages; most users only need wns_io.
add_library(wns_io_proto STATIC ${proto_out}/wearable_imu.pb.cc)
target_include_directories(wns_io_proto SYSTEM PUBLIC ${proto_out})
target_link_libraries(wns_io_proto PUBLIC protobuf::libprotobuf)
set_target_properties(wns_io_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The delimited ImuBatch codec: bytes in, checked frames out, no transport;
# what the transports below and the fuzz target (tests/fuzz) share.
add_library(wns_io_frames
  src/batch_conversion.cpp
  src/frame_decoder.cpp
  src/frame_encoder.cpp
  src/outlet.cpp
  src/sample_check.cpp)
target_include_directories(wns_io_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_io_frames PUBLIC wns_pdr PRIVATE wns_io_proto wns_warnings)

# The fuzz build (WNS_FUZZ) needs only the codec.
if(WNS_FUZZ)
  return()
endif()

add_library(wns_io
  src/csv_batcher.cpp
  src/csv_line_decoder.cpp
  src/csv_replay_source.cpp
  src/options.cpp
  src/replay_clock.cpp
  src/tcp_connection.cpp
  src/serial_source.cpp
  src/tcp_source.cpp
  src/udp_source.cpp)
target_include_directories(wns_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wns_io
  PUBLIC wns_io_frames wns_pdr wns_pdr_io Boost::headers Boost::system Threads::Threads
  PRIVATE wns_io_proto wns_warnings)
