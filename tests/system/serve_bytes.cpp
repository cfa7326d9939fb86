// Test helper: serves a file's bytes to the first TCP client on 127.0.0.1,
// in pieces of varying size at a given byte rate, as a receiver bridge
// (str2str) would, then closes. usage: serve_bytes FILE PORT BYTES_PER_S
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: serve_bytes FILE PORT BYTES_PER_S\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const double rate = std::atof(argv[3]);
  namespace ip = boost::asio::ip;
  boost::asio::io_context io;
  ip::tcp::acceptor acceptor(
      io, ip::tcp::endpoint(ip::make_address("127.0.0.1"), static_cast<unsigned short>(std::atoi(argv[2]))));
  ip::tcp::socket socket = acceptor.accept();
  std::size_t sent = 0;
  std::size_t piece = 1;
  const auto start = std::chrono::steady_clock::now();
  while (sent < bytes.size()) {
    piece = piece * 7 % 1499 + 1;  // 1 to 1499 bytes, varying
    const std::size_t n = std::min(piece, bytes.size() - sent);
    boost::asio::write(socket, boost::asio::buffer(bytes.data() + sent, n));
    sent += n;
    std::this_thread::sleep_until(start + std::chrono::duration<double>(sent / rate));
  }
  std::printf("served %zu bytes\n", sent);
  return 0;
}
