#include "wns/io/serial_source.hpp"

#include "asio_handle.hpp"

namespace wns::io {
namespace asio = boost::asio;

namespace {

asio::serial_port_base::parity::type to_asio(Parity p) {
  switch (p) {
    case Parity::kOdd: return asio::serial_port_base::parity::odd;
    case Parity::kEven: return asio::serial_port_base::parity::even;
    case Parity::kNone: break;
  }
  return asio::serial_port_base::parity::none;
}

asio::serial_port_base::stop_bits::type to_asio(StopBits s) {
  switch (s) {
    case StopBits::kOnePointFive: return asio::serial_port_base::stop_bits::onepointfive;
    case StopBits::kTwo: return asio::serial_port_base::stop_bits::two;
    case StopBits::kOne: break;
  }
  return asio::serial_port_base::stop_bits::one;
}

asio::serial_port_base::flow_control::type to_asio(FlowControl f) {
  switch (f) {
    case FlowControl::kSoftware: return asio::serial_port_base::flow_control::software;
    case FlowControl::kHardware: return asio::serial_port_base::flow_control::hardware;
    case FlowControl::kNone: break;
  }
  return asio::serial_port_base::flow_control::none;
}

}  // namespace

SerialSource::SerialSource(asio::io_context& io, SerialOptions options, Handlers handlers)
    : options_(std::move(options)), place_("serial " + options_.device_path), outlet_(std::move(handlers)), port_(io) {}

SerialSource::~SerialSource() { stop(); }

void SerialSource::start() {
  if (running_) return;
  boost::system::error_code ec;
  const char* step = "open";
  port_.open(options_.device_path, ec);
  // Each setting is applied in turn; the first that the device refuses is named.
  auto set = [&](const auto& option, const char* name) {
    if (!ec) {
      port_.set_option(option, ec);
      step = name;
    }
  };
  set(asio::serial_port_base::baud_rate(options_.baud_rate), "baud_rate");
  set(asio::serial_port_base::character_size(options_.character_size), "character_size");
  set(asio::serial_port_base::parity(to_asio(options_.parity)), "parity");
  set(asio::serial_port_base::stop_bits(to_asio(options_.stop_bits)), "stop_bits");
  set(asio::serial_port_base::flow_control(to_asio(options_.flow_control)), "flow_control");
  throw_if_failed(ec, port_, place_ + ": " + step);
  if (options_.payload == SerialPayload::kProtobuf)
    frames_ = std::make_unique<FrameDecoder>(place_, options_.max_frame_bytes, outlet_);
  else lines_ = std::make_unique<CsvLineDecoder>(place_, options_.csv, outlet_);
  running_ = true;
  read();
}

void SerialSource::stop() {
  if (!running_) return;
  running_ = false;
  close_quietly(port_);
}

void SerialSource::read() {
  port_.async_read_some(asio::buffer(buffer_),
                        [this, alive = liveness_.token()](const boost::system::error_code& ec, std::size_t n) {
                          if (alive.expired() || !running_) return;
                          if (n > 0) {
                            outlet_.bytes_received(n);
                            if (frames_) frames_->feed(buffer_.data(), n);
                            if (lines_) lines_->feed(buffer_.data(), n);
                            if (!running_) return;  // a handler stopped the source
                          }
                          if (ec) {
                            close_stream(ec.message());
                            return;
                          }
                          read();
                        });
}

void SerialSource::close_stream(const std::string& why) {
  if (frames_) frames_->finish();
  if (lines_) lines_->finish();
  running_ = false;
  close_quietly(port_);
  outlet_.error({ErrorKind::kTransport, place_, "read: " + why});
  outlet_.end();
}

}  // namespace wns::io
