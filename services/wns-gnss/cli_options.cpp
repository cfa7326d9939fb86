#include "cli_options.hpp"

#include <wns/gnss/signals.hpp>
#include <wns/service/cli.hpp>
#include <wns/service/shutdown.hpp>

#include <cstdlib>

namespace wns::gnss_cli {

using namespace wns::gnss;

namespace {

using wns::service::Config;

constexpr const char* kSystems = "GECJ";

/// gnss.systems: letters of G, E, C, J with optional commas; "" when it parses.
std::string check_systems(const std::string& list) {
  std::string error;
  return system_letters(list, kSystems, error) ? "" : error;
}

/// gnss.frequencies: "all" or 1 to 5; "" when it parses.
std::string check_frequencies(const std::string& v) {
  if (v == "all") return "";
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  return !v.empty() && end == v.c_str() + v.size() && n >= 1 && n <= 5 ? "" : "1 to 5 or 'all'";
}

void declare_keys(Config& c) {
  wns::service::add_common_keys(c);
  c.add_string("input.obs", "", "RINEX 2.10-3.05 observation file (--rinex OBS NAV)");
  c.add_string("input.nav", "", "RINEX navigation file, with input.obs or input.android");
  c.add_string("input.ubx", "", "u-blox log (RXM-RAWX, RXM-SFRBX: the ephemerides come from the log)");
  c.add_string("input.android", "", "Android GnssLogger text log (Raw records, GPS L1), with input.nav");
  c.add_string("output.pos", "", "solutions in RTKLIB .pos form (required)");
  c.add_string("solver.mode", "filter",
               "filter: the GNSS-only filter (constant velocity, receiver clocks, each satellite's slow errors, "
               "the carrier phase), a position on every epoch after its start; spp: single point per epoch "
               "with fault exclusion",
               [](const std::string& v) { return v == "spp" || v == "filter" ? "" : "'spp' or 'filter'"; });
  c.add_string("gnss.systems", "G,E,C,J",
               "constellations, e.g. G,E (every one with broadcast orbits: G GPS, E Galileo, C BeiDou, J QZSS)",
               check_systems);
  c.add_string("gnss.frequencies", "all",
               "bands per satellite in each system's preference order, 1 to 5 or all (1: single frequency with "
               "the broadcast ionosphere model)",
               check_frequencies);
  c.add_double("solver.elevation_mask_deg", 10.0, 0.0, 89.999, "deg", "elevation mask");
  c.add_bool("solver.smooth", false,
             "--mode filter: write the fixed-interval smoothed (RTS) solutions, each stretch between the filter's "
             "(re)starts on its own");
  c.add_bool("solver.phase_differences", true,
             "--mode filter: the carrier phase differenced between epochs (RINEX L, RXM-RAWX cpMes, Android "
             "AccumulatedDeltaRange) as a measurement of the receiver's displacement, cycle slips tested");
  c.add_string(
      "solver.adapt_noise", "auto",
      "--mode filter, single-frequency epochs without carrier phase: learn the code and Doppler noise "
      "from the filter's innovations (on), keep the nominal model (off), or auto: on for Android logs, "
      "whose chipsets misstate their noise",
      [](const std::string& v) { return v == "auto" || v == "on" || v == "off" ? "" : "'auto', 'on' or 'off'"; });
  c.add_bool("solver.keep_failed_chi2", false,
             "keep single point solutions whose chi-square test fails after exclusions");
  c.add_double("truth.lat_deg", 0.0, -90.0, 90.0, "deg", "accuracy statistics against this fixed position");
  c.add_double("truth.lon_deg", 0.0, -180.0, 360.0, "deg", "with truth.lat_deg");
  c.add_double("truth.height_m", 0.0, -1e4, 1e5, "m", "ellipsoidal height, with truth.lat_deg");
  c.add_bool("truth.header", false, "accuracy statistics against the RINEX header's APPROX POSITION XYZ");
  c.add_string("truth.reference", "", "horizontal statistics against the Q = 1 epochs of an RTKLIB .pos file");
}

wns::service::CliSpec spec() {
  wns::service::CliSpec s;
  s.name = "wns-gnss";
  s.summary = "Positions from RINEX files (--rinex OBS NAV), a u-blox log (--ubx FILE) or an Android GnssLogger\n"
              "log (--android LOG NAV), by single point or the GNSS-only filter, to RTKLIB .pos (--out), with\n"
              "accuracy statistics against --truth LAT_DEG LON_DEG H_M, --truth header or --reference REF.pos.";
  s.flag_keys = {{"--ubx", "input.ubx"},
                 {"--out", "output.pos"},
                 {"--mode", "solver.mode"},
                 {"--systems", "gnss.systems"},
                 {"--frequencies", "gnss.frequencies"},
                 {"--elevation-mask", "solver.elevation_mask_deg"},
                 {"--reference", "truth.reference"}};
  s.multi_value_flags = {{"--rinex", {{"input.obs", "input.nav"}, "", ""}},
                         {"--android", {{"input.android", "input.nav"}, "", ""}},
                         {"--truth", {{"truth.lat_deg", "truth.lon_deg", "truth.height_m"}, "header", "truth.header"}}};
  s.switch_flags = {{"--keep-failed-chi2", "solver.keep_failed_chi2"}, {"--smooth", "solver.smooth"}};
  return s;
}

/// The options together: one input, a header truth only with RINEX, an output.
std::string check_complete(const Options& o) {
  const int inputs = !o.obs_path.empty() + !o.ubx_path.empty() + !o.android_path.empty();
  if (inputs != 1) return "exactly one of --rinex OBS NAV, --ubx FILE and --android LOG NAV is required";
  if (o.nav_path.empty() && o.ubx_path.empty()) return "input.nav: a navigation file is required";
  if (o.truth_from_header && o.obs_path.empty())
    return "--truth header: only a RINEX observation file has a header position";
  if (o.out_path.empty()) return "--out is required";
  if (o.smooth && o.mode != "filter") return "--smooth smooths the GNSS-only filter: give --mode filter too";
  return "";
}

Options options_from(const Config& c) {
  Options o;
  o.obs_path = c.get_string("input.obs");
  o.nav_path = c.get_string("input.nav");
  o.ubx_path = c.get_string("input.ubx");
  o.android_path = c.get_string("input.android");
  o.out_path = c.get_string("output.pos");
  o.mode = c.get_string("solver.mode");
  std::string unused;
  o.systems = system_letters(c.get_string("gnss.systems"), kSystems, unused).value_or("");  // checked at load
  const std::string f = c.get_string("gnss.frequencies");
  o.max_frequencies = f == "all" ? 0 : std::atoi(f.c_str());
  o.elevation_mask_deg = c.get_double("solver.elevation_mask_deg");
  o.keep_failed_chi2 = c.get_bool("solver.keep_failed_chi2");
  o.smooth = c.get_bool("solver.smooth");
  o.phase_differences = c.get_bool("solver.phase_differences");
  const std::string adapt = c.get_string("solver.adapt_noise");
  o.adapt_noise = adapt == "on" || (adapt == "auto" && !o.android_path.empty());
  o.has_truth = c.is_set("truth.lat_deg") || c.is_set("truth.lon_deg") || c.is_set("truth.height_m");
  o.truth_lat_deg = c.get_double("truth.lat_deg");
  o.truth_lon_deg = c.get_double("truth.lon_deg");
  o.truth_height_m = c.get_double("truth.height_m");
  o.truth_from_header = c.get_bool("truth.header");
  o.reference_path = c.get_string("truth.reference");
  return o;
}

}  // namespace

std::optional<Options> parse_options(int argc, char** argv, int& exit_status) {
  Config config;
  declare_keys(config);
  exit_status = wns::service::parse_command_line(argc, argv, spec(), config,
                                                 [](const Config& c) { return check_complete(options_from(c)); });
  if (exit_status >= 0) return std::nullopt;
  return options_from(config);
}

}  // namespace wns::gnss_cli
