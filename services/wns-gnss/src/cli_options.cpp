#include "cli_options.hpp"

#include <cstdlib>

namespace wns::gnss::cli {

namespace {
bool to_double(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}
}  // namespace

std::string usage() {
  return "usage: wns-gnss (--rinex OBS NAV | --ubx FILE | --android LOG NAV) --out SOLUTION.pos [options]\n"
         "inputs:\n"
         "  --rinex OBS NAV       RINEX 2.10-3.05 observation and navigation files\n"
         "  --ubx FILE            u-blox log (RXM-RAWX, RXM-SFRBX: the ephemerides come from the log)\n"
         "  --android LOG NAV     Android GnssLogger text log (Raw records, GPS L1) with a RINEX navigation file\n"
         "  --out FILE            solutions in RTKLIB .pos form (required)\n"
         "options:\n"
         "  --mode spp|filter     spp: single point per epoch with fault exclusion (default); filter: the\n"
         "                        GNSS-only filter (constant velocity, receiver clocks), a position on every\n"
         "                        epoch after its start\n"
         "  --systems LIST        constellations, e.g. G,E (default G,E,C,J: every one with broadcast orbits:\n"
         "                        G GPS, E Galileo, C BeiDou, J QZSS)\n"
         "  --frequencies N|all   bands per satellite in each system's preference order (default all;\n"
         "                        1: single frequency with the broadcast ionosphere model)\n"
         "  --elevation-mask DEG  elevation mask (default 10)\n"
         "  --keep-failed-chi2    keep single point solutions whose chi-square test fails after exclusions\n"
         "  --truth LAT_DEG LON_DEG H_M | --truth header\n"
         "                        accuracy statistics against a fixed position (header: APPROX POSITION XYZ)\n"
         "  --reference REF.pos   horizontal statistics against the Q = 1 epochs of an RTKLIB .pos file\n"
         "  --help                this text\n";
}

std::optional<Options> parse_options(int argc, char** argv, std::string& error) {
  Options o;
  auto need = [&](int i, int n, const std::string& name) {
    if (i + n >= argc) {
      error = name + " needs " + std::to_string(n) + " value(s)";
      return false;
    }
    return true;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rinex") {
      if (!need(i, 2, a)) return std::nullopt;
      o.obs_path = argv[++i];
      o.nav_path = argv[++i];
    } else if (a == "--android") {
      if (!need(i, 2, a)) return std::nullopt;
      o.android_path = argv[++i];
      o.nav_path = argv[++i];
    } else if (a == "--ubx") {
      if (!need(i, 1, a)) return std::nullopt;
      o.ubx_path = argv[++i];
    } else if (a == "--reference") {
      if (!need(i, 1, a)) return std::nullopt;
      o.reference_path = argv[++i];
    } else if (a == "--mode") {
      if (!need(i, 1, a)) return std::nullopt;
      o.mode = argv[++i];
      if (o.mode != "spp" && o.mode != "filter") {
        error = "--mode: 'spp' or 'filter' (got '" + o.mode + "')";
        return std::nullopt;
      }
    } else if (a == "--systems") {
      if (!need(i, 1, a)) return std::nullopt;
      o.systems.clear();
      for (char c : std::string(argv[++i])) {
        if (c == ',') continue;
        if (c != 'G' && c != 'E' && c != 'C' && c != 'J') {
          error = std::string("--systems: unsupported system '") + c + "' (G, E, C, J)";
          return std::nullopt;
        }
        o.systems.push_back(c);
      }
      if (o.systems.empty()) {
        error = "--systems: empty";
        return std::nullopt;
      }
    } else if (a == "--frequencies") {
      if (!need(i, 1, a)) return std::nullopt;
      const std::string v = argv[++i];
      double n = 0.0;
      if (v == "all") {
        o.max_frequencies = 0;
      } else if (to_double(v, n) && n >= 1.0 && n <= 5.0 && n == static_cast<int>(n)) {
        o.max_frequencies = static_cast<int>(n);
      } else {
        error = "--frequencies: 1 to 5 or 'all' (got '" + v + "')";
        return std::nullopt;
      }
    } else if (a == "--out") {
      if (!need(i, 1, a)) return std::nullopt;
      o.out_path = argv[++i];
    } else if (a == "--elevation-mask") {
      if (!need(i, 1, a)) return std::nullopt;
      if (!to_double(argv[++i], o.elevation_mask_deg) || o.elevation_mask_deg < 0.0 || o.elevation_mask_deg >= 90.0) {
        error = "--elevation-mask: not an angle in [0, 90) deg";
        return std::nullopt;
      }
    } else if (a == "--keep-failed-chi2") {
      o.keep_failed_chi2 = true;
    } else if (a == "--truth") {
      if (!need(i, 1, a)) return std::nullopt;
      if (std::string(argv[i + 1]) == "header") {
        o.truth_from_header = true;
        ++i;
        continue;
      }
      if (!need(i, 3, a)) return std::nullopt;
      if (!to_double(argv[i + 1], o.truth_lat_deg) || !to_double(argv[i + 2], o.truth_lon_deg) ||
          !to_double(argv[i + 3], o.truth_height_m) || o.truth_lat_deg < -90.0 || o.truth_lat_deg > 90.0) {
        error = "--truth: expects LAT_DEG LON_DEG H_M or 'header'";
        return std::nullopt;
      }
      o.has_truth = true;
      i += 3;
    } else if (a == "--help" || a == "-h") {
      error = "";
      return std::nullopt;
    } else {
      error = "unknown option '" + a + "'";
      return std::nullopt;
    }
  }
  const int inputs = !o.obs_path.empty() + !o.ubx_path.empty() + !o.android_path.empty();
  if (inputs != 1) {
    error = "exactly one of --rinex OBS NAV, --ubx FILE and --android LOG NAV is required";
    return std::nullopt;
  }
  if (o.truth_from_header && o.obs_path.empty()) {
    error = "--truth header: only a RINEX observation file has a header position";
    return std::nullopt;
  }
  if (o.out_path.empty()) {
    error = "--out is required";
    return std::nullopt;
  }
  return o;
}

}  // namespace wns::gnss::cli
