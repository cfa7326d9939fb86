#include "device_input.hpp"

#include "wns/dds/convert.hpp"
#include "wns/io/csv_replay_source.hpp"
#include "wns/io/serial_source.hpp"
#include "wns/io/tcp_source.hpp"
#include "wns/io/udp_source.hpp"
#include "wns/pdr/front_end.hpp"
#include "wns/pdr/io/network_json.hpp"
#include "wns/pdr/neural_step_length.hpp"
#include "wns/service/io_watchdog.hpp"
#include "wns/service/log.hpp"
#include "wns/service/notify.hpp"
#include "wns/service/shutdown.hpp"

#include "wns.h"
#include "wns/nav/time_constants.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

#include <map>
#include <memory>

namespace wns::sensor_gateway {

using service::ConfigError;

void add_device_keys(service::Config& c) {
  c.add_string("udp.bind_address", "127.0.0.1", "UDP input: address to bind");
  c.add_int("udp.port", 0, 0, 65535, "", "UDP input: port (0: ephemeral, printed at start)");
  c.add_string("tcp.mode", "server", "TCP input: client or server");
  c.add_string("tcp.address", "127.0.0.1", "TCP input: peer (client) or bind address (server)");
  c.add_int("tcp.port", 0, 0, 65535, "", "TCP input: port");
  c.add_double("tcp.reconnect_interval_s", 1.0, 0.01, 3600.0, "s", "TCP client: wait before reconnecting");
  c.add_string("serial.device", "", "serial input: device path, e.g. /dev/ttyUSB0");
  c.add_int("serial.baud_rate", 115200, 50, 4000000, "bit/s", "serial input: baud rate");
  c.add_int("serial.character_size", 8, 5, 8, "bits", "serial input: data bits");
  c.add_string("serial.parity", "none", "serial input: none, odd or even");
  c.add_string("serial.stop_bits", "1", "serial input: 1, 1.5 or 2");
  c.add_string("serial.flow_control", "none", "serial input: none, software or hardware");
  c.add_string("serial.payload", "protobuf", "serial input: protobuf (delimited ImuBatch frames) or csv lines");
  c.add_string("csv.path", "", "CSV input: file to replay");
  c.add_string("csv.format", "generic", "CSV input (and csv serial lines): generic, navigine, oxford, longmont-imu");
  c.add_string("csv.device_id", "device-000", "CSV input: device id of the file's samples");
  c.add_string("csv.pace", "recorded", "CSV input: recorded (at the file's pace) or fast");
  c.add_double("csv.rate", 1.0, 0.001, 10000.0, "", "CSV input: multiplier of the recorded pace");
  c.add_double("csv.time_offset_s", 0.0, -wns::nav::kSecondsPerWeek_s, wns::nav::kSecondsPerWeek_s, "s",
               "CSV input (and csv serial lines): seconds added to the times once on GPS time; unset: the "
               "format's own, -18 for longmont-imu (its clock is GPS time written as Unix time, as wns-fuse "
               "--imu-time-offset takes it), 0 for the others");
  c.add_int("imu.batch_size", 10, 1, 256, "", "samples per ImuBatch");
  c.add_int("imu.gps_week", 0, 0, 10000, "",
            "GPS week stamped on the samples and steps of inputs whose times carry none (protobuf frames, "
            "generic, navigine and oxford lines); longmont-imu takes its week from its Unix times and must "
            "not set it");
  c.add_string("pdr.model", "", "step-length network weights (JSON); empty: Weinberg model");
}

namespace {

template <class Options>
void must_validate(const Options& o, const std::string& prefix) {
  const std::vector<std::string> errors = o.validate(prefix);
  if (!errors.empty()) throw ConfigError(errors.front());
}

/// The csv.time_offset_s key, or the format's own offset when it is not set.
pdr::io::ImuTimeOptions time_options(const service::Config& c, pdr::io::ImuFormat format) {
  pdr::io::ImuTimeOptions t;
  t.offset_s = c.is_set("csv.time_offset_s") ? c.get_double("csv.time_offset_s")
                                             : pdr::io::default_time_offset_s(format);
  return t;
}

/// A format with absolute times gives the week; a configured one would be a second source.
void check_week_source(const service::Config& c, pdr::io::ImuFormat format) {
  if (pdr::io::has_absolute_time(format) && c.is_set("imu.gps_week")) {
    throw ConfigError("imu.gps_week: csv.format " + c.get_string("csv.format") +
                      " gives each sample's GPS week from its Unix time; leave imu.gps_week unset");
  }
}

io::SerialOptions serial_options(const service::Config& c) {
  io::SerialOptions o;
  o.device_path = c.get_string("serial.device");
  o.baud_rate = static_cast<unsigned>(c.get_int("serial.baud_rate"));
  o.character_size = static_cast<unsigned>(c.get_int("serial.character_size"));
  if (!io::parse_parity(c.get_string("serial.parity"), o.parity))
    throw ConfigError("serial.parity: must be none, odd or even");
  if (!io::parse_stop_bits(c.get_string("serial.stop_bits"), o.stop_bits))
    throw ConfigError("serial.stop_bits: must be 1, 1.5 or 2");
  if (!io::parse_flow_control(c.get_string("serial.flow_control"), o.flow_control)) {
    throw ConfigError("serial.flow_control: must be none, software or hardware");
  }
  if (!io::parse_serial_payload(c.get_string("serial.payload"), o.payload))
    throw ConfigError("serial.payload: must be protobuf or csv");
  if (!pdr::io::parse_format(c.get_string("csv.format"), o.csv.format)) throw ConfigError("csv.format: unknown format");
  o.csv.device_id = c.get_string("csv.device_id");
  o.csv.batch_size = static_cast<std::size_t>(c.get_int("imu.batch_size"));
  o.csv.time = time_options(c, o.csv.format);
  if (o.payload == io::SerialPayload::kCsv) check_week_source(c, o.csv.format);
  must_validate(o, "serial");
  return o;
}

io::CsvReplayOptions csv_options(const service::Config& c) {
  io::CsvReplayOptions o;
  o.path = c.get_string("csv.path");
  if (!pdr::io::parse_format(c.get_string("csv.format"), o.format)) throw ConfigError("csv.format: unknown format");
  o.device_id = c.get_string("csv.device_id");
  if (!io::parse_replay_pace(c.get_string("csv.pace"), o.pace)) throw ConfigError("csv.pace: must be recorded or fast");
  o.rate_multiplier = c.get_double("csv.rate");
  o.batch_size = static_cast<std::size_t>(c.get_int("imu.batch_size"));
  o.time = time_options(c, o.format);
  check_week_source(c, o.format);
  must_validate(o, "csv");
  return o;
}

io::UdpOptions udp_options(const service::Config& c) {
  io::UdpOptions o;
  o.bind_address = c.get_string("udp.bind_address");
  o.port = static_cast<int>(c.get_int("udp.port"));
  must_validate(o, "udp");
  return o;
}

io::TcpOptions tcp_options(const service::Config& c) {
  io::TcpOptions o;
  if (!io::parse_tcp_mode(c.get_string("tcp.mode"), o.mode)) throw ConfigError("tcp.mode: must be client or server");
  o.address = c.get_string("tcp.address");
  o.port = static_cast<int>(c.get_int("tcp.port"));
  o.reconnect_interval_s = c.get_double("tcp.reconnect_interval_s");
  must_validate(o, "tcp");
  return o;
}

/// One front end per device, created on its first frame. A frame's week is
/// its own when the input's times carry one, else the configured imu.gps_week.
class Devices {
 public:
  Devices(const service::Config& c, dds::WearerWriters& imu, dds::WearerWriters& steps)
      : imu_(imu), steps_(steps), week_(static_cast<int>(c.get_int("imu.gps_week"))) {
    const std::string& model = c.get_string("pdr.model");
    if (model.empty()) {
      model_ = std::make_unique<pdr::WeinbergModel>();
    } else {
      pdr::NetworkWeights w;
      std::string error;
      if (!pdr::io::read_network_json(model, w, error)) throw ConfigError("pdr.model: " + error);
      model_ = std::make_unique<pdr::NeuralStepLength>(w);
    }
  }

  void on_frame(const io::ImuFrame& f) {
    const int week = f.gps_week >= 0 ? f.gps_week : week_;
    msg::ImuBatch batch;
    batch.device_id(f.device_id);
    batch.batch_number(f.sequence);
    batch.gps_week(static_cast<std::uint16_t>(week));
    for (const pdr::ImuSample& s : f.samples) {
      msg::ImuSample m;
      m.t_s(s.t_s);
      m.accel_mps2({s.accel_mps2.x(), s.accel_mps2.y(), s.accel_mps2.z()});
      m.has_gyro(s.has_gyro);
      m.gyro_radps({s.gyro_radps.x(), s.gyro_radps.y(), s.gyro_radps.z()});
      batch.samples().push_back(m);
    }
    imu_.for_device(f.device_id)->write(&batch);
    auto it = devices_.find(f.device_id);
    if (it == devices_.end()) {
      it = devices_.emplace(f.device_id, Device{std::make_unique<pdr::FrontEnd>(pdr::FrontEndOptions{}, *model_), week})
               .first;
      service::log_info("new device " + f.device_id);
    }
    it->second.week = week;
    for (const pdr::ImuSample& s : f.samples) it->second.front_end->process(s);
    publish_steps(f.device_id, it->second);
  }

  /// The input ended: each front end closes its last bout, and its steps go out.
  void finish() {
    for (auto& [id, d] : devices_) {
      d.front_end->finish();
      publish_steps(id, d);
    }
  }
  std::uint64_t steps_sent() const { return steps_sent_; }

 private:
  struct Device {
    std::unique_ptr<pdr::FrontEnd> front_end;
    int week = 0;  ///< of its latest frame
  };

  void publish_steps(const std::string& id, Device& d) {
    for (const pdr::StepRecord& r : d.front_end->take_steps()) {
      msg::StepEvent m = dds::to_msg(id, d.week, r.event);
      steps_.for_device(id)->write(&m);
      ++steps_sent_;
    }
  }

  dds::WearerWriters& imu_;
  dds::WearerWriters& steps_;
  int week_;
  std::unique_ptr<pdr::StepLengthModel> model_;
  std::map<std::string, Device> devices_;
  std::uint64_t steps_sent_ = 0;
};

/// Inputs whose times carry no week take imu.gps_week; said once when it was left at 0.
void note_week_source(const service::Config& c) {
  const std::string& kind = c.get_string("input.kind");
  pdr::io::ImuFormat format = pdr::io::ImuFormat::kGeneric;
  pdr::io::parse_format(c.get_string("csv.format"), format);
  const bool lines = kind == "csv" || (kind == "serial" && c.get_string("serial.payload") == "csv");
  if (lines && pdr::io::has_absolute_time(format)) return;
  if (!c.is_set("imu.gps_week")) {
    service::log_warn("imu.gps_week is not set: the " + kind +
                      " input's times carry no GPS week, so its samples and steps go out on week 0");
  }
}

}  // namespace

void check_device_keys(const service::Config& c) {
  const std::string& kind = c.get_string("input.kind");
  if (kind == "serial") serial_options(c);
  if (kind == "csv") csv_options(c);
  if (kind == "udp") udp_options(c);
  if (kind == "tcp") tcp_options(c);
}

int run_device_input(const service::Config& c, dds::WearerWriters& imu, dds::WearerWriters& steps,
                     std::function<void(std::function<void()>)> on_stop) {
  boost::asio::io_context io;
  Devices devices(c, imu, steps);
  note_week_source(c);
  io::Handlers handlers;
  handlers.on_frame = [&devices](const io::ImuFrame& f) { devices.on_frame(f); };
  handlers.on_error = [](const io::StreamError& e) { service::log_warn(e.text()); };
  handlers.on_end = [&io, &devices] {
    devices.finish();
    io.stop();
  };
  std::unique_ptr<io::ImuSource> source;
  const std::string& kind = c.get_string("input.kind");
  if (kind == "serial") source = std::make_unique<io::SerialSource>(io, serial_options(c), handlers);
  else if (kind == "csv") source = std::make_unique<io::CsvReplaySource>(io, csv_options(c), handlers);
  else if (kind == "udp") source = std::make_unique<io::UdpSource>(io, udp_options(c), handlers);
  else source = std::make_unique<io::TcpSource>(io, tcp_options(c), handlers);
  try {
    source->start();
  } catch (const std::exception& e) {
    service::log_error(e.what());
    return service::kExitInput;
  }
  if (auto* udp = dynamic_cast<io::UdpSource*>(source.get())) {
    service::log_info("listening on udp port " + std::to_string(udp->local_endpoint().port()));
  }
  if (auto* tcp = dynamic_cast<io::TcpSource*>(source.get())) {
    service::log_info("tcp on port " + std::to_string(tcp->endpoint().port()));
  }
  on_stop([&io] { boost::asio::post(io, [&io] { io.stop(); }); });
  // Watchdog pings from a timer on the io thread, which also runs every
  // frame handler: a handler that hangs (a blocked DDS write) stops them.
  const service::Notifier& notifier = service::systemd_notifier();
  service::WatchdogPing watchdog(notifier);
  const service::IoWatchdog pings(io, watchdog);
  notifier.ready("reading " + kind + " input");
  io.run();
  notifier.stopping();
  source->stop();
  const io::SourceCounters counters = source->counters();
  service::log_info("frames " + std::to_string(counters.frames) + ", samples " + std::to_string(counters.samples) +
                    ", rejected " + std::to_string(counters.rejected()) + ", steps sent " +
                    std::to_string(devices.steps_sent()));
  return service::kExitOk;
}

}  // namespace wns::sensor_gateway
