// A simulated wearable: sends a recorded IMU file as delimited Protobuf
// ImuBatch frames over UDP to 127.0.0.1, with malformed datagrams mixed in.
// usage: send_imu FILE FORMAT PORT DEVICE_ID   (prints the counts it sent)
#include "wns/io/frame_encoder.hpp"
#include "wns/pdr/io/imu_readers.hpp"

#include <boost/asio.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <thread>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: send_imu FILE FORMAT PORT DEVICE_ID\n");
    return 2;
  }
  wns::pdr::io::ImuFormat format;
  wns::pdr::io::ImuLog log;
  std::string error;
  if (!wns::pdr::io::parse_format(argv[2], format) || !wns::pdr::io::read_imu_file(argv[1], format, log, error)) {
    std::fprintf(stderr, "send_imu: %s\n", error.c_str());
    return 2;
  }
  boost::asio::io_context io;
  boost::asio::ip::udp::socket socket(io, boost::asio::ip::udp::v4());
  const boost::asio::ip::udp::endpoint to(boost::asio::ip::make_address("127.0.0.1"),
                                          static_cast<unsigned short>(std::atoi(argv[3])));
  int good = 0;
  int bad = 0;
  std::uint64_t sequence = 0;
  for (std::size_t i = 0; i + 10 <= log.samples.size(); i += 10) {
    wns::io::ImuFrame frame;
    frame.device_id = argv[4];
    frame.sequence = sequence++;
    frame.samples.assign(log.samples.begin() + static_cast<long>(i), log.samples.begin() + static_cast<long>(i) + 10);
    socket.send_to(boost::asio::buffer(wns::io::encode_frame(frame)), to);
    ++good;
    if (good % 50 == 0) {
      socket.send_to(boost::asio::buffer(std::string("\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff", 11)), to);
      wns::io::ImuFrame nan = frame;
      nan.samples[3].accel_mps2.x() = std::numeric_limits<double>::quiet_NaN();
      socket.send_to(boost::asio::buffer(wns::io::encode_frame(nan)), to);
      bad += 2;
    }
    // 1000 datagrams/s, 100 times a phone's rate: fast, and within what a
    // loaded machine's socket buffer holds (UDP drops what overflows it).
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::printf("good_frames %d bad_frames %d\n", good, bad);
  return 0;
}
