#include "ubx_input.hpp"

#include "wns/gnss/filter_epoch.hpp"
#include "wns/gnss/log_epochs.hpp"
#include "wns/gnss/spp_fde.hpp"
#include "wns/nav/geodesy.hpp"
#include "wns/service/io_watchdog.hpp"
#include "wns/service/log.hpp"
#include "wns/service/notify.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>

#include <array>
#include <fstream>
#include <iterator>
#include <memory>

namespace wns::gnss_gateway {

using service::ConfigError;

void add_ubx_keys(service::Config& c) {
  c.add_string("ubx.file", "", "UBX log file (RXM-RAWX, RXM-SFRBX, NAV-PVT) for input ubx");
  c.add_string("ubx.tcp", "", "HOST:PORT of a UBX TCP stream (str2str, a receiver bridge) for input ubx-tcp");
  c.add_string("ubx.serial", "", "serial device of the receiver for input ubx-serial, e.g. /dev/ttyACM0");
  c.add_int("ubx.baud", 115200, 1200, 4000000, "bit/s", "serial line rate for input ubx-serial");
  c.add_string("ubx.systems", "GEC", "systems to use: every one the filter takes by default (G, E, C); e.g. G or GE");
  c.add_string("ubx.device_id", "device-000", "the wearer the receiver belongs to");
  c.add_double("ubx.elevation_mask_deg", 10.0, 0.0, 60.0, "deg", "satellites below are left out");
  c.add_bool("ubx.phase_differences", true,
             "each epoch carries its carrier phase differenced against the previous epoch (cycle slips tested)");
  c.add_string(
      "ubx.navigation", "received",
      "input ubx: received (each epoch with the ephemerides decoded before it and no ionosphere "
      "estimate, as the receiver gave them live) or whole-log (the log post-processed as wns-fuse reads "
      "it: every ephemeris in it, the GPS L1-L2C ionosphere's centred mean, single point fixes for the "
      "approximate position; the same epochs as wns-fuse)",
      [](const std::string& v) { return v == "received" || v == "whole-log" ? "" : "must be received or whole-log"; });
}

UbxEpochs::UbxEpochs(const service::Config& c)
    : systems_(c.get_string("ubx.systems")),
      mask_rad_(c.get_double("ubx.elevation_mask_deg") * nav::kDegToRad),
      framer_("ubx"),
      decoder_("ubx", 0),
      phase_(c.get_bool("ubx.phase_differences")) {}

std::vector<UbxEpochs::Epoch> UbxEpochs::feed(const std::uint8_t* data, std::size_t n) {
  std::vector<Epoch> out;
  // Frame by frame: an epoch uses only the ephemerides decoded before it, as
  // a live receiver's would (a whole file read at once is no different).
  for (const gnss::UbxFrame& f : framer_.feed(data, n)) {
    ++counters_.frames;
    decoder_.add(f, log_);
    take_epochs(out);
  }
  counters_.bad_frames = framer_.bad_frames();
  return out;
}

void UbxEpochs::take_epochs(std::vector<Epoch>& out) {
  std::vector<gnss::ParseError> errors = framer_.take_errors();
  errors.insert(errors.end(), log_.errors.begin(), log_.errors.end());
  log_.errors.clear();
  for (const gnss::ParseError& e : errors) service::log_warn(gnss::to_string(e));
  counters_.decode_errors += static_cast<long>(errors.size());
  // The receiver's own fix is the approximate position for elevations and atmosphere.
  for (const gnss::NavPvt& p : log_.pvt) {
    if (!p.gnss_fix_ok) continue;
    approx_ecef_m_ =
        nav::ecef_from_geodetic(nav::Geodetic{p.lat_deg * nav::kDegToRad, p.lon_deg * nav::kDegToRad, p.height_m});
    has_position_ = true;
  }
  log_.pvt.clear();
  gnss::MeasurementOptions m;
  m.systems = systems_;
  for (const gnss::RawxEpoch& r : log_.rawx) {
    ++counters_.epochs;
    const gnss::ObsEpoch obs = rawx_observations_.next(r);
    const gnss::CandidateSet cs = gnss::build_candidates(obs, log_.ephemerides, m);
    const std::vector<gnss::PhaseStep> steps = tracker_.update(cs);  // every epoch, for the next one's differences
    if (!has_position_) {
      // No receiver fix yet: a single point of this epoch, if it has one.
      gnss::SppFdeOptions so;
      so.elevation_mask_rad = mask_rad_;
      const gnss::SppFdeResult s = gnss::solve_spp_fde(cs, log_.klobuchar_gps, Eigen::Vector3d::Zero(), so);
      if (s.ok) {
        approx_ecef_m_ = s.r_ecef_m;
        has_position_ = true;
      }
    }
    if (!has_position_) {
      ++counters_.unusable_epochs;
      continue;
    }
    gnss::FilterEpochOptions fo;
    fo.elevation_mask_rad = mask_rad_;
    gnss::FilterEpochResult fe =
        gnss::filter_epoch(cs, nav::geodetic_from_ecef(approx_ecef_m_), log_.klobuchar_gps, nullptr, fo);
    if (fe.epoch.satellites.empty()) {
      ++counters_.unusable_epochs;
      continue;
    }
    if (phase_) {
      fe.epoch.phase = gnss::tracked_phase_differences(tracker_, cs, steps, nav::geodetic_from_ecef(approx_ecef_m_),
                                                       log_.klobuchar_gps, fo);
    }
    out.push_back(Epoch{r.time.week, std::move(fe.epoch)});
  }
  log_.rawx.clear();
}

void UbxEpochs::end_of_stream() {
  framer_.finish();
  for (const gnss::ParseError& e : framer_.take_errors()) {
    service::log_warn(gnss::to_string(e));
    ++counters_.decode_errors;
  }
  counters_.bad_frames = framer_.bad_frames();
}

UbxEpochs::Counters UbxEpochs::counters() const { return counters_; }

namespace {

// ubx.navigation=whole-log: the epochs as wns-fuse prepares them (common/gnss log_epochs).
std::vector<UbxEpochs::Epoch> whole_log_epochs(const service::Config& c, const std::string& path,
                                               const std::vector<std::uint8_t>& bytes) {
  const gnss::UbxStream stream = gnss::split_ubx(bytes, path);  // as read_ubx_log reads it for wns-fuse
  const gnss::UbxLog log = gnss::decode_ubx_log(stream, path);
  for (const gnss::ParseError& e : log.errors) service::log_warn(gnss::to_string(e));
  gnss::LogEpochOptions o;
  o.systems = c.get_string("ubx.systems");
  o.elevation_mask_deg = c.get_double("ubx.elevation_mask_deg");
  o.phase_differences = c.get_bool("ubx.phase_differences");
  if (const std::vector<std::string> bad = o.validate("ubx"); !bad.empty()) throw ConfigError(bad.front());
  const gnss::LogEpochs prepared = gnss::prepare_log_epochs(log, o);
  for (const std::string& n : prepared.notes) service::log_info("UBX " + path + ": " + n);
  std::vector<UbxEpochs::Epoch> out;
  for (const gnss::LogEpoch& e : prepared.epochs) {
    if (e.usable) out.push_back(UbxEpochs::Epoch{e.time.week, e.epoch});
  }
  service::log_info("UBX " + path + " (whole log): frames " + std::to_string(stream.frames.size()) + ", errors " +
                    std::to_string(log.errors.size()) + ", epochs " + std::to_string(prepared.epochs.size()) +
                    ", unusable " + std::to_string(prepared.epochs.size() - out.size()) + ", ephemerides " +
                    std::to_string(log.ephemerides.size()) + ", single point failures " +
                    std::to_string(prepared.counters.spp_failures));
  return out;
}

}  // namespace

std::vector<UbxEpochs::Epoch> load_ubx_file(const service::Config& c) {
  const std::string path = c.get_string("ubx.file");
  if (path.empty()) throw ConfigError("ubx.file: a UBX log is needed for input ubx");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("ubx.file: cannot read " + path);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<UbxEpochs::Epoch> epochs;
  if (c.get_string("ubx.navigation") == "whole-log") {
    epochs = whole_log_epochs(c, path, bytes);
  } else {
    UbxEpochs decoder(c);
    epochs = decoder.feed(bytes.data(), bytes.size());
    const UbxEpochs::Counters k = decoder.counters();
    service::log_info("UBX " + path + ": frames " + std::to_string(k.frames) + ", bad " + std::to_string(k.bad_frames) +
                      ", epochs " + std::to_string(k.epochs) + ", unusable " + std::to_string(k.unusable_epochs) +
                      ", ephemerides " + std::to_string(decoder.log().ephemerides.size()));
  }
  if (epochs.empty()) throw ConfigError("ubx.file: no usable epoch in " + path);
  return epochs;
}

namespace {

// One byte stream (a TCP connection or a serial port) read asynchronously,
// reopened a second after it fails or closes.
class StreamReader {
 public:
  StreamReader(boost::asio::io_context& io, const service::Config& c,
               const std::function<void(const UbxEpochs::Epoch&)>& on_epoch)
      : io_(io),
        tcp_(c.get_string("ubx.tcp")),
        serial_(c.get_string("ubx.serial")),
        baud_(static_cast<unsigned>(c.get_int("ubx.baud"))),
        socket_(io),
        port_(io),
        timer_(io),
        decoder_(c),
        on_epoch_(on_epoch) {}

  void open() {
    boost::system::error_code ec;
    if (!serial_.empty()) {
      port_.open(serial_, ec);
      if (!ec) port_.set_option(boost::asio::serial_port::baud_rate(baud_), ec);
      if (ec) return retry("serial " + serial_ + ": " + ec.message());
      service::log_info("reading UBX from " + serial_ + " at " + std::to_string(baud_) + " bit/s");
      return read();
    }
    const std::size_t colon = tcp_.rfind(':');
    boost::asio::ip::tcp::resolver resolver(io_);
    const auto endpoints = resolver.resolve(tcp_.substr(0, colon), tcp_.substr(colon + 1), ec);
    if (!ec) boost::asio::connect(socket_, endpoints, ec);
    if (ec) return retry("tcp " + tcp_ + ": " + ec.message());
    service::log_info("reading UBX from tcp " + tcp_);
    read();
  }

  const UbxEpochs& decoder() const { return decoder_; }

 private:
  void read() {
    auto handler = [this](const boost::system::error_code& ec, std::size_t n) {
      if (ec) return retry(std::string(serial_.empty() ? "tcp " + tcp_ : "serial " + serial_) + ": " + ec.message());
      for (const UbxEpochs::Epoch& e : decoder_.feed(buffer_.data(), n)) on_epoch_(e);
      read();
    };
    if (!serial_.empty()) {
      port_.async_read_some(boost::asio::buffer(buffer_), handler);
    } else {
      socket_.async_read_some(boost::asio::buffer(buffer_), handler);
    }
  }

  void retry(const std::string& why) {
    service::log_warn(why + "; reopening in 1 s");
    decoder_.end_of_stream();
    boost::system::error_code ignored;
    socket_.close(ignored);
    port_.close(ignored);
    timer_.expires_after(std::chrono::seconds(1));
    timer_.async_wait([this](const boost::system::error_code& ec) {
      if (!ec) open();
    });
  }

  boost::asio::io_context& io_;
  std::string tcp_;
  std::string serial_;
  unsigned baud_;
  boost::asio::ip::tcp::socket socket_;
  boost::asio::serial_port port_;
  boost::asio::steady_timer timer_;
  UbxEpochs decoder_;
  std::function<void(const UbxEpochs::Epoch&)> on_epoch_;
  std::array<std::uint8_t, 4096> buffer_{};
};

}  // namespace

int run_ubx_stream(const service::Config& c, const std::function<void(const UbxEpochs::Epoch&)>& on_epoch,
                   std::function<void(std::function<void()>)> set_stopper) {
  const std::string tcp = c.get_string("ubx.tcp");
  if (c.get_string("ubx.serial").empty() &&
      (tcp.empty() || tcp.rfind(':') == std::string::npos || tcp.rfind(':') == 0 || tcp.rfind(':') + 1 == tcp.size())) {
    throw ConfigError(tcp.empty() ? "ubx.tcp or ubx.serial: one is needed for a live UBX input"
                                  : "ubx.tcp: '" + tcp + "' is not HOST:PORT");
  }
  boost::asio::io_context io;
  StreamReader reader(io, c, on_epoch);
  set_stopper([&io] { io.stop(); });
  reader.open();
  // Watchdog pings from a timer on the io thread, which also decodes the
  // stream and publishes: a handler that hangs stops them. Ready once the
  // first open was tried; a receiver that is not there yet is retried every
  // second, as the log says.
  const service::Notifier& notifier = service::systemd_notifier();
  service::WatchdogPing watchdog(notifier);
  const service::IoWatchdog pings(io, watchdog);
  notifier.ready("reading UBX from " +
                 (c.get_string("ubx.serial").empty() ? "tcp " + tcp : c.get_string("ubx.serial")));
  io.run();
  notifier.stopping();
  const UbxEpochs::Counters k = reader.decoder().counters();
  service::log_info("UBX stream: frames " + std::to_string(k.frames) + ", bad " + std::to_string(k.bad_frames) +
                    ", epochs " + std::to_string(k.epochs) + ", unusable " + std::to_string(k.unusable_epochs) +
                    ", decoding errors " + std::to_string(k.decode_errors));
  return 0;
}

}  // namespace wns::gnss_gateway
