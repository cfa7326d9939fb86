#include "wns/export/writers.hpp"

namespace wns::exports {

bool parse_format(const std::string& text, Format& out) {
  for (const Format f : {Format::kGpx, Format::kKml, Format::kGeoJson, Format::kCsv, Format::kNmea}) {
    if (text == format_name(f)) {
      out = f;
      return true;
    }
  }
  return false;
}

const char* format_name(Format f) {
  switch (f) {
    case Format::kGpx: return "gpx";
    case Format::kKml: return "kml";
    case Format::kGeoJson: return "geojson";
    case Format::kCsv: return "csv";
    case Format::kNmea: return "nmea";
  }
  return "unknown";
}

}  // namespace wns::exports
