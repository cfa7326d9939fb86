// Known answers for each writer and for GPS to UTC: a few poses give exactly
// the expected text. Expected values were worked out outside the code under
// test: dates with Python's datetime (GPS epoch 1980-01-06 plus weeks and
// seconds, minus the leap seconds), NMEA checksums as the XOR of the body's
// characters (see NmeaChecksum* below).
#include "sample_tracks.hpp"

#include "wns/export/utc.hpp"
#include "wns/export/writers.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace wns::exports {
namespace {

using testing::first_point;
using testing::second_point;
using testing::two_point_track;

// ---- GPS to UTC ----

TEST(GpsToUtc, WeekTwentyTwoHundredIsTheSixthOfMarch2022LessEighteenSeconds) {
  EXPECT_EQ(iso8601(gps_to_utc(2200, 100.5, 3)), "2022-03-06T00:01:22.500Z");
  EXPECT_EQ(iso8601(gps_to_utc(2200, 0.0, 0)), "2022-03-05T23:59:42Z");
}

TEST(GpsToUtc, RoundingCarriesIntoMinutesHoursAndTheDate) {
  // 77.9996 - 18 = 59.9996 s, to 3 decimals 60.000: 00:01:00.000.
  EXPECT_EQ(iso8601(gps_to_utc(2200, 77.9996, 3)), "2022-03-06T00:01:00.000Z");
  // The last 0.4 ms of a UTC day at 0.01 s: the next day's midnight.
  const UtcTime u = gps_to_utc(2200, 86400.0 + 18.0 - 0.0004, 2);
  EXPECT_EQ(u.day, 7);
  EXPECT_EQ(u.hour, 0);
  EXPECT_EQ(u.second, 0);
  EXPECT_EQ(u.fraction, 0);
}

TEST(GpsToUtc, LeapSecondsFollowTheIersTable) {
  EXPECT_EQ(gps_utc_leap_seconds(0, 0.0), 0);           // 1980-01-06
  EXPECT_EQ(gps_utc_leap_seconds(1325, 259200.0), 13);  // 2005-06-01
  EXPECT_EQ(gps_utc_leap_seconds(1564, 432000.0), 15);  // 2010-01-01
  EXPECT_EQ(gps_utc_leap_seconds(1721, 172800.0), 16);  // 2013-01-01
  EXPECT_EQ(gps_utc_leap_seconds(1877, 432000.0), 17);  // 2016-01-01
  EXPECT_EQ(gps_utc_leap_seconds(2200, 100.5), 18);
}

TEST(GpsToUtc, TheLeapSecondAtTheEndOf2016MovesTheOffsetFromSeventeenToEighteen) {
  // GPS week 1930 starts 2017-01-01 00:00:00 GPS time; UTC midnight came 18 s later.
  EXPECT_EQ(gps_utc_leap_seconds(1930, 16.0), 17);
  EXPECT_EQ(iso8601(gps_to_utc(1930, 16.0, 0)), "2016-12-31T23:59:59Z");
  EXPECT_EQ(gps_utc_leap_seconds(1930, 18.0), 18);
  EXPECT_EQ(iso8601(gps_to_utc(1930, 18.0, 0)), "2017-01-01T00:00:00Z");
}

// ---- NMEA ----

TEST(NmeaChecksum, MatchesThePublishedTextbookSentences) {
  // The GGA and RMC examples every NMEA reference quotes, with their checksums.
  EXPECT_EQ(nmea_sentence("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"),
            "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47");
  EXPECT_EQ(nmea_sentence("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W"),
            "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A");
}

TEST(NmeaChecksum, IsTheXorOfTheCharacters) {
  // 'G' 0x47 ^ 'P' 0x50 = 0x17; ^ 'G' 0x47 = 0x50.
  EXPECT_EQ(nmea_checksum("GP"), 0x17U);
  EXPECT_EQ(nmea_checksum("GPG"), 0x50U);
  EXPECT_EQ(nmea_checksum(""), 0U);
}

TEST(NmeaWriter, WritesGgaThenRmcPerPoseWithTheKnownText) {
  std::ostringstream out;
  write_nmea(out, two_point_track());
  // First pose: 36.5 N = 36 deg 30.000000', 127.25 E = 127 deg 15.000000';
  // speed hypot(1.2, 0.5) = 1.3 m/s = 2.527 kn; course atan2(0.5, 1.2) = 22.62 deg.
  // Second: 33.45 S = 33 deg 27', 70.666666667 W = 70 deg 40.000000' (0.00000002' rounds away);
  // at rest, so the course is the heading, 1 rad = 57.30 deg; dead reckoning: quality 6, RMC mode E.
  EXPECT_EQ(out.str(), "$GPGGA,000122.50,3630.000000,N,12715.000000,E,1,05,,52.000,M,,M,,*6C\r\n"
                       "$GPRMC,000122.50,A,3630.000000,N,12715.000000,E,2.527,22.62,060322,,,A*5F\r\n"
                       "$GPGGA,000123.25,3327.000000,S,07040.000000,W,6,03,,52.125,M,,M,,*67\r\n"
                       "$GPRMC,000123.25,A,3327.000000,S,07040.000000,W,0.000,57.30,060322,,,E*50\r\n");
}

TEST(NmeaWriter, EverySentenceFitsTheEightyTwoCharacterLimit) {
  // NMEA 0183: at most 82 characters from '$' to the line end, CR LF included.
  std::ostringstream out;
  write_nmea(out, testing::walk("w", 50, -89.5, -179.5, 30.0, 2200, 604000.0));
  std::istringstream lines(out.str());
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    ASSERT_FALSE(line.empty());
    EXPECT_EQ(line.back(), '\r');
    EXPECT_LE(line.size() + 1, 82U) << line;  // + the '\n' getline took
  }
  EXPECT_EQ(n, 100);
}

TEST(NmeaWriter, RoundedMinutesCarryIntoTheDegrees) {
  TrackPoint p = first_point();
  p.latitude_deg = 10.9999999999;  // 10 deg 59.999999994' -> 11 deg 00.000000'
  std::ostringstream out;
  write_nmea(out, Track{"x", {p}});
  EXPECT_NE(out.str().find(",1100.000000,N,"), std::string::npos) << out.str();
}

TEST(NmeaWriter, AnInitializingPoseIsMarkedInvalid) {
  TrackPoint p = first_point();
  p.mode = Mode::kInitializing;
  std::ostringstream out;
  write_nmea(out, Track{"x", {p}});
  EXPECT_NE(out.str().find(",E,0,05,"), std::string::npos) << out.str();  // GGA quality 0
  EXPECT_NE(out.str().find("GPRMC,000122.50,V,"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(",060322,,,N*"), std::string::npos) << out.str();
}

// ---- GPX ----

const char* const kGpxHeader =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<gpx version=\"1.1\" creator=\"wns-export\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
    "xmlns:wns=\"urn:wns-gps:gpx:1\">\n"
    "  <metadata>\n"
    "    <desc>wns-gps fused poses. ele: WGS-84 ellipsoidal height (no geoid model). The 1-sigma position "
    "uncertainty (m) is in each point's wns:pose extension; hdop is not given.</desc>\n"
    "  </metadata>\n";

TEST(GpxWriter, WritesATrackWithTimesAndTheUncertaintyExtension) {
  std::ostringstream out;
  write_gpx(out, {two_point_track()});
  // sigma: sqrt(4) = 2, sqrt(9) = 3; sqrt(4.41) = 2.1, sqrt(6.25) = 2.5.
  // heading 0.25 rad = 14.3239 deg, 0.01 rad = 0.5730 deg; 1 rad = 57.2958, 0.02 rad = 1.1459.
  EXPECT_EQ(out.str(),
            std::string(kGpxHeader) +
                "  <trk>\n    <name>wearer-7</name>\n    <trkseg>\n"
                "      <trkpt lat=\"36.500000000\" lon=\"127.250000000\">\n"
                "        <ele>52.000</ele>\n"
                "        <time>2022-03-06T00:01:22.500Z</time>\n"
                "        <sat>5</sat>\n"
                "        <extensions>\n"
                "          <wns:pose><wns:step>1</wns:step><wns:mode>tightly_coupled</wns:mode>"
                "<wns:sigma_north_m>2.0000</wns:sigma_north_m><wns:sigma_east_m>3.0000</wns:sigma_east_m>"
                "<wns:cov_north_east_m2>0.500000</wns:cov_north_east_m2><wns:heading_deg>14.3239</wns:heading_deg>"
                "<wns:heading_sigma_deg>0.5730</wns:heading_sigma_deg>"
                "<wns:satellites_rejected>1</wns:satellites_rejected></wns:pose>\n"
                "        </extensions>\n"
                "      </trkpt>\n"
                "      <trkpt lat=\"-33.450000000\" lon=\"-70.666666667\">\n"
                "        <ele>52.125</ele>\n"
                "        <time>2022-03-06T00:01:23.250Z</time>\n"
                "        <sat>3</sat>\n"
                "        <extensions>\n"
                "          <wns:pose><wns:step>2</wns:step><wns:mode>dead_reckoning</wns:mode>"
                "<wns:sigma_north_m>2.1000</wns:sigma_north_m><wns:sigma_east_m>2.5000</wns:sigma_east_m>"
                "<wns:cov_north_east_m2>-0.250000</wns:cov_north_east_m2><wns:heading_deg>57.2958</wns:heading_deg>"
                "<wns:heading_sigma_deg>1.1459</wns:heading_sigma_deg>"
                "<wns:satellites_rejected>0</wns:satellites_rejected></wns:pose>\n"
                "        </extensions>\n"
                "      </trkpt>\n"
                "    </trkseg>\n  </trk>\n"
                "</gpx>\n");
}

TEST(GpxWriter, EscapesTheDeviceId) {
  std::ostringstream out;
  write_gpx(out, {Track{"a\"b,<c>&'", {first_point()}}});
  EXPECT_NE(out.str().find("<name>a&quot;b,&lt;c&gt;&amp;&apos;</name>"), std::string::npos) << out.str();
}

TEST(GpxWriter, WritesOneTrkPerTrack) {
  std::ostringstream out;
  write_gpx(out, {Track{"a", {first_point()}}, Track{"b", {second_point()}}});
  const std::string s = out.str();
  EXPECT_NE(s.find("<name>a</name>"), std::string::npos);
  EXPECT_NE(s.find("<name>b</name>"), std::string::npos);
  EXPECT_LT(s.find("<name>a</name>"), s.find("lat=\"-33.450000000\""));
  EXPECT_GT(s.find("<name>b</name>"), s.find("lat=\"36.500000000\""));
}

// ---- KML ----

TEST(KmlWriter, WritesAPlacemarkLineStringInLonLatOrder) {
  std::ostringstream out;
  write_kml(out, {two_point_track()});
  // Largest 1-sigma horizontal: sqrt(4 + 9) = 3.6056 (against sqrt(4.41 + 6.25) = 3.2650).
  EXPECT_EQ(out.str(),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n"
            "  <Document>\n"
            "    <name>wns-export</name>\n"
            "    <Placemark>\n"
            "      <name>wearer-7</name>\n"
            "      <description>2 poses from 2022-03-06T00:01:22.500Z to 2022-03-06T00:01:23.250Z; heights WGS-84 "
            "ellipsoidal</description>\n"
            "      <TimeSpan><begin>2022-03-06T00:01:22.500Z</begin><end>2022-03-06T00:01:23.250Z</end></TimeSpan>\n"
            "      <ExtendedData>\n"
            "        <Data name=\"poses\"><value>2</value></Data>\n"
            "        <Data name=\"initializing\"><value>0</value></Data>\n"
            "        <Data name=\"tightly_coupled\"><value>1</value></Data>\n"
            "        <Data name=\"dead_reckoning\"><value>1</value></Data>\n"
            "        <Data name=\"sigma_horizontal_max_m\"><value>3.6056</value></Data>\n"
            "      </ExtendedData>\n"
            "      <LineString>\n"
            "        <coordinates>\n"
            "          127.250000000,36.500000000,52.000\n"
            "          -70.666666667,-33.450000000,52.125\n"
            "        </coordinates>\n"
            "      </LineString>\n"
            "    </Placemark>\n"
            "  </Document>\n"
            "</kml>\n");
}

TEST(KmlWriter, ASinglePoseIsAPoint) {
  std::ostringstream out;
  write_kml(out, {Track{"a", {first_point()}}});
  EXPECT_NE(out.str().find("<Point><coordinates>127.250000000,36.500000000,52.000</coordinates></Point>"),
            std::string::npos)
      << out.str();
  EXPECT_EQ(out.str().find("LineString"), std::string::npos);
}

// ---- GeoJSON ----

TEST(GeoJsonWriter, WritesAFeatureCollectionWithLonLatPositions) {
  std::ostringstream out;
  write_geojson(out, {two_point_track()});
  EXPECT_EQ(out.str(),
            "{\"type\": \"FeatureCollection\", \"features\": [\n"
            "{\"type\": \"Feature\", \"geometry\": {\"type\": \"LineString\", \"coordinates\": "
            "[[127.250000000, 36.500000000, 52.000], [-70.666666667, -33.450000000, 52.125]]}, "
            "\"properties\": {\"device_id\": \"wearer-7\", \"poses\": 2, "
            "\"modes\": {\"initializing\": 0, \"tightly_coupled\": 1, \"dead_reckoning\": 1}, "
            "\"start_time\": \"2022-03-06T00:01:22.500Z\", \"end_time\": \"2022-03-06T00:01:23.250Z\", "
            "\"height_reference\": \"WGS-84 ellipsoid\", "
            "\"times\": [\"2022-03-06T00:01:22.500Z\", \"2022-03-06T00:01:23.250Z\"], \"steps\": [1, 2], "
            "\"point_modes\": [\"tightly_coupled\", \"dead_reckoning\"], \"sigma_north_m\": [2.0000, 2.1000], "
            "\"sigma_east_m\": [3.0000, 2.5000], \"cov_north_east_m2\": [0.500000, -0.250000]}}\n"
            "]}\n");
}

TEST(GeoJsonWriter, EscapesTheDeviceIdAsJson) {
  std::ostringstream out;
  write_geojson(out, {Track{"a\"b\\c\n", {first_point()}}});
  EXPECT_NE(out.str().find("\"device_id\": \"a\\\"b\\\\c\\u000a\""), std::string::npos) << out.str();
}

// ---- CSV ----

TEST(CsvWriter, WritesAHeaderWithUnitsAndOneRowPerPose) {
  std::ostringstream out;
  write_csv(out, {two_point_track()});
  EXPECT_EQ(out.str(),
            "device_id,gps_week,tow_s,utc,step,mode,latitude_deg,longitude_deg,height_m,north_m,east_m,"
            "velocity_north_mps,velocity_east_mps,heading_deg,step_length_m,cov_nn_m2,cov_ne_m2,cov_ee_m2,"
            "sigma_north_m,sigma_east_m,heading_sigma_deg,satellites_used,satellites_rejected\n"
            "wearer-7,2200,100.500,2022-03-06T00:01:22.500Z,1,tightly_coupled,36.500000000,127.250000000,52.000,"
            "0.5000,0.2500,1.2000,0.5000,14.3239,0.7000,4.000000,0.500000,9.000000,2.0000,3.0000,0.5730,5,1\n"
            "wearer-7,2200,101.250,2022-03-06T00:01:23.250Z,2,dead_reckoning,-33.450000000,-70.666666667,52.125,"
            "1.0000,-0.5000,0.0000,0.0000,57.2958,0.7200,4.410000,-0.250000,6.250000,2.1000,2.5000,1.1459,3,0\n");
}

TEST(CsvWriter, QuotesADeviceIdWithACommaOrQuote) {
  std::ostringstream out;
  write_csv(out, {Track{"a,\"b\"", {first_point()}}});
  EXPECT_NE(out.str().find("\n\"a,\"\"b\"\"\",2200,"), std::string::npos) << out.str();
}

// ---- tracks and checks ----

TEST(TrackSet, GroupsByDeviceAndSortsEachTrackByTime) {
  TrackSet set;
  TrackPoint late = first_point();
  late.tow_s = 200.0;
  set.add("b", late);
  set.add("a", second_point());
  set.add("b", first_point());
  const std::vector<Track> tracks = set.tracks();
  ASSERT_EQ(tracks.size(), 2U);
  EXPECT_EQ(tracks[0].device_id, "a");
  EXPECT_EQ(tracks[1].device_id, "b");
  ASSERT_EQ(tracks[1].points.size(), 2U);
  EXPECT_EQ(tracks[1].points[0].tow_s, 100.5);
  EXPECT_EQ(tracks[1].points[1].tow_s, 200.0);
  EXPECT_EQ(set.points(), 3U);
}

TEST(CheckPoint, RejectsValuesTheFormatsCannotCarry) {
  EXPECT_EQ(check_point(first_point()), "");
  TrackPoint p = first_point();
  p.latitude_deg = 91.0;
  EXPECT_NE(check_point(p), "");
  p = first_point();
  p.longitude_deg = std::nan("");
  EXPECT_NE(check_point(p), "");
  p = first_point();
  p.tow_s = 604800.0;
  EXPECT_NE(check_point(p), "");
  p = first_point();
  p.cov_ne_m2 = 7.0;  // 4 * 9 - 49 < 0
  EXPECT_NE(check_point(p), "");
  p = first_point();
  p.cov_nn_m2 = -1.0;
  EXPECT_NE(check_point(p), "");
}

TEST(Formats, ParseTheirNames) {
  Format f = Format::kGpx;
  for (const char* name : {"gpx", "kml", "geojson", "csv", "nmea"}) {
    ASSERT_TRUE(parse_format(name, f)) << name;
    EXPECT_STREQ(format_name(f), name);
  }
  EXPECT_FALSE(parse_format("shp", f));
}

}  // namespace
}  // namespace wns::exports
