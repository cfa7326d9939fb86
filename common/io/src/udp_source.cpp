#include "wns/io/udp_source.hpp"

#include "asio_handle.hpp"
#include "wns/io/endpoint_text.hpp"

#include <stdexcept>

namespace wns::io {
namespace asio = boost::asio;
using asio::ip::udp;

namespace {
constexpr std::size_t kMaxDatagramBytes = 65536;  // any UDP payload fits
}

UdpSource::UdpSource(asio::io_context& io, UdpOptions options, Handlers handlers)
    : options_(std::move(options)),
      outlet_(std::move(handlers)),
      socket_(io),
      buffer_(kMaxDatagramBytes),
      decoder_("udp", options_.max_frame_bytes, outlet_) {}

UdpSource::~UdpSource() { stop(); }

void UdpSource::start() {
  if (running_) return;
  const std::string where = "udp " + options_.bind_address + ":" + std::to_string(options_.port);
  boost::system::error_code ec;
  const asio::ip::address address = asio::ip::make_address(options_.bind_address, ec);
  if (ec) throw std::runtime_error(where + ": bind_address: " + ec.message());
  const udp::endpoint endpoint(address, static_cast<unsigned short>(options_.port));
  socket_.open(endpoint.protocol(), ec);
  if (!ec) socket_.bind(endpoint, ec);
  if (!ec) local_ = socket_.local_endpoint(ec);
  throw_if_failed(ec, socket_, where + ": bind");
  place_ = "udp " + endpoint_text(local_);
  running_ = true;
  receive();
}

void UdpSource::stop() {
  if (!running_) return;
  running_ = false;
  close_quietly(socket_);
}

void UdpSource::receive() {
  socket_.async_receive_from(
      asio::buffer(buffer_), sender_,
      [this, alive = liveness_.token()](const boost::system::error_code& ec, std::size_t n) {
        if (alive.expired() || !running_) return;
        if (ec) {
          // e.g. an ICMP port-unreachable echoed back: report and keep listening.
          outlet_.error({ErrorKind::kTransport, place_, "receive: " + ec.message()});
        } else {
          ++datagrams_;
          outlet_.bytes_received(n);
          decoder_.reset(place_ + " datagram " + std::to_string(datagrams_) + " from " + endpoint_text(sender_));
          decoder_.feed(buffer_.data(), n);
          decoder_.finish();
          if (!running_) return;
        }
        receive();
      });
}

}  // namespace wns::io
