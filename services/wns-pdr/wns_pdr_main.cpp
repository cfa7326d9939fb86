// wns-pdr: steps, step lengths and heading from a raw IMU log.
//
//   wns-pdr --input FILE --format navigine|oxford|longmont-imu|generic
//           [--json] [--track OUT.csv] [--model WEIGHTS.json]
//           [--config FILE] [--set pdr.KEY=VALUE]
//
// Each flag sets a pdr.* key (declare_keys); --help lists them. Without
// --model the step length is the Weinberg fallback. --json writes exactly one
// line: {"format": "wns-pdr/1", "steps": N, "distance_m": D,
// "mean_step_length_m": L, "duration_s": T}. Bad lines and dropped samples
// are reported on stderr as FILE:LINE: message; processing continues.
#include "run_front_end.hpp"
#include "wns/pdr/io/network_json.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/shutdown.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace {

/// The pdr.* keys, beside the common ones.
void declare_keys(wns::service::Config& config) {
  wns::service::add_common_keys(config);
  config.add_string("pdr.input", "", "the raw IMU log to read (required)");
  config.add_string(
      "pdr.format", "", "the log's format: navigine, oxford, longmont-imu or generic (required)",
      [](const std::string& v) {
        wns::pdr::io::ImuFormat f;
        return v.empty() || wns::pdr::io::parse_format(v, f) ? "" : "must be navigine, oxford, longmont-imu or generic";
      });
  config.add_bool("pdr.json", false,
                  "print exactly one wns-pdr/1 JSON line (steps, distance_m, mean_step_length_m, duration_s) "
                  "instead of the text summary");
  config.add_string("pdr.track", "", "CSV file to write one line per step to (empty: none)");
  config.add_string("pdr.model", "",
                    "step-length network weights, wns-pdr-network/1 JSON from wns-pdr-train (empty: the "
                    "Weinberg fallback)");
}

double distance_m(const wns::pdr_cli::RunResult& r) {
  double d = 0.0;
  for (const wns::pdr::StepRecord& s : r.steps) d += s.event.length_m;
  return d;
}

double mean_step_m(const wns::pdr_cli::RunResult& r) {
  return r.steps.empty() ? 0.0 : distance_m(r) / static_cast<double>(r.steps.size());
}

/// --track: one CSV line per step; false when the file cannot be written.
bool write_track(const std::string& path, const wns::pdr_cli::RunResult& r) {
  std::ofstream out(path);
  if (!out) return false;
  out << "t_s,frequency_hz,length_m,heading_rad,heading_increment_rad,quality\n";
  char buf[160];
  for (const wns::pdr::StepRecord& s : r.steps) {
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.4f,%.6f,%.6f,%.3f\n", s.event.t_s, s.event.frequency_hz,
                  s.event.length_m, s.heading_rad, s.event.heading_increment_rad, s.event.quality);
    out << buf;
  }
  return static_cast<bool>(out);
}

/// --json: exactly one line.
void print_json(const wns::pdr_cli::RunResult& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{\"format\": \"wns-pdr/1\", \"steps\": %zu, \"distance_m\": %.3f, \"mean_step_length_m\": %.4f, "
                "\"duration_s\": %.3f}",
                r.steps.size(), distance_m(r), mean_step_m(r), r.duration_s);
  std::cout << buf << "\n";
}

/// The text summary, with the log's own true figures where it has them.
void print_summary(const std::string& input, const wns::pdr::io::ImuLog& log, const wns::pdr_cli::RunResult& r) {
  const std::size_t n = r.steps.size();
  char buf[256];
  std::cout << "input            " << input << "\n";
  std::snprintf(buf, sizeof buf,
                "samples          %zu read, %zu lines rejected, %zu samples dropped, %zu gaps\n"
                "duration         %.2f s\n"
                "steps            %zu\n"
                "distance         %.2f m\n"
                "mean step length %.3f m\n",
                log.samples.size(), r.lines_rejected, r.samples_dropped, r.gaps, r.duration_s, n, distance_m(r),
                mean_step_m(r));
  std::cout << buf;
  if (log.has_true_steps) {
    std::snprintf(buf, sizeof buf, "true steps       %.0f (error %+.1f %%)\n", log.true_steps,
                  100.0 * (static_cast<double>(n) - log.true_steps) / log.true_steps);
    std::cout << buf;
  }
  if (log.has_true_mean_step_length) {
    std::snprintf(buf, sizeof buf, "true step length %.3f m\n", log.true_mean_step_length_m);
    std::cout << buf;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wns::pdr;
  wns::service::Config config;
  declare_keys(config);
  wns::service::CliSpec spec;
  spec.name = "wns-pdr";
  spec.summary =
      "Detects the steps in a raw IMU log and gives their lengths (the --model network, else the Weinberg "
      "fallback) and the heading, then prints a summary (with the log's true step count and step length where "
      "it has them) or, with --json, one wns-pdr/1 line. Bad lines and dropped samples are reported on stderr "
      "as FILE:LINE: message; processing continues. A log without one valid sample exits with status 5.";
  spec.flag_keys = {
      {"--input", "pdr.input"}, {"--format", "pdr.format"}, {"--track", "pdr.track"}, {"--model", "pdr.model"}};
  spec.switch_flags = {{"--json", "pdr.json"}};
  const auto required = [](const wns::service::Config& c) {
    if (c.get_string("pdr.input").empty()) return std::string("--input FILE (pdr.input) is required");
    if (c.get_string("pdr.format").empty())
      return std::string("--format (pdr.format) is required: navigine, oxford, longmont-imu or generic");
    return std::string();
  };
  if (const int status = wns::service::parse_command_line(argc, argv, spec, config, required); status >= 0)
    return status;
  const std::string input = config.get_string("pdr.input");
  const std::string track = config.get_string("pdr.track");
  const std::string model_path = config.get_string("pdr.model");
  io::ImuFormat format;
  io::parse_format(config.get_string("pdr.format"), format);  // the key's check accepted it

  std::unique_ptr<StepLengthModel> model = std::make_unique<WeinbergModel>();
  if (!model_path.empty()) {
    NetworkWeights w;
    std::string error;
    if (!io::read_network_json(model_path, w, error)) {
      std::cerr << "wns-pdr: " << error << "\n";
      return wns::service::kExitInput;
    }
    model = std::make_unique<NeuralStepLength>(w);
  }

  io::ImuLog log;
  std::string error;
  if (!io::read_imu_file(input, format, log, error)) {
    std::cerr << "wns-pdr: " << error << "\n";
    return wns::service::kExitInput;
  }
  if (log.samples.empty()) {
    std::cerr << "wns-pdr: " << input << ": no valid IMU sample (" << log.issues.size() << " lines rejected)\n";
    return wns::service::kExitInput;
  }
  const wns::pdr_cli::RunResult r = wns::pdr_cli::run_front_end(input, log, FrontEndOptions{}, *model, std::cerr);
  if (!track.empty() && !write_track(track, r)) {
    std::cerr << "wns-pdr: cannot write " << track << "\n";
    return 1;
  }
  if (config.get_bool("pdr.json")) {
    print_json(r);
  } else {
    print_summary(input + " (" + config.get_string("pdr.format") + ")", log, r);
  }
  return 0;
}
