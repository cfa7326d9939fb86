// The five export formats, each a pure function of the tracks writing text
// to a stream. Coordinates: degrees with 9 decimals (about 0.1 mm), heights
// in metres with 3. Heights are WGS-84 ellipsoidal: no geoid model is
// applied, and every format says so where it has room.
#pragma once

#include "wns/export/track.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace wns::exports {

enum class Format { kGpx, kKml, kGeoJson, kCsv, kNmea };
/// From "gpx", "kml", "geojson", "csv" or "nmea"; false for anything else.
bool parse_format(const std::string& text, Format& out);
const char* format_name(Format f);

/// GPX 1.1: one trk per track, one trkseg, a trkpt per point with ele, time
/// (UTC, ms) and sat. hdop is left out: it is a geometry factor, not a sigma;
/// the 1-sigma position uncertainty, the covariance, step, mode and heading go
/// in each trkpt's extensions as a wns:pose element (namespace urn:wns-gps:gpx:1).
void write_gpx(std::ostream& out, const std::vector<Track>& tracks);

/// KML 2.2: a Document with one Placemark per track (LineString, or Point
/// for a single pose) with a TimeSpan and ExtendedData (poses, mode counts,
/// largest 1-sigma horizontal uncertainty). Altitude mode is left at its
/// default (clampToGround): KML's absolute altitude is above sea level, ours
/// is ellipsoidal.
void write_kml(std::ostream& out, const std::vector<Track>& tracks);

/// GeoJSON (RFC 7946): a FeatureCollection, one Feature per track (LineString
/// of [lon, lat, height], or Point for a single pose) whose properties hold
/// device_id, poses, mode counts, start and end times, and per point arrays
/// parallel to the coordinates: times, steps, modes and the uncertainty.
void write_geojson(std::ostream& out, const std::vector<Track>& tracks);

/// CSV (RFC 4180, CRLF-free: lines end in \n): a header naming each column
/// with its unit, then one row per point, track after track.
void write_csv(std::ostream& out, const std::vector<Track>& tracks);

/// NMEA 0183: a GGA then an RMC sentence per point of one track, in time
/// order, \r\n line ends. Talker GP. Fix quality: tightly coupled 1 (GPS),
/// dead reckoning 6 (estimated; RMC status A, mode E), initializing 0 (RMC
/// status V, mode N). Altitude is the ellipsoidal height and the geoid
/// separation field is left empty; HDOP is left empty.
void write_nmea(std::ostream& out, const Track& track);

/// An NMEA sentence from its body (what goes between '$' and '*'): "$body*HH".
std::string nmea_sentence(const std::string& body);
/// XOR of the characters of body, as NMEA checksums are.
unsigned nmea_checksum(const std::string& body);

}  // namespace wns::exports
