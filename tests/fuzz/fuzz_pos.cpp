// libFuzzer target: any text through the RTKLIB .pos reader and its
// helpers. Nothing may throw; errors name a line of the input; epochs have
// finite positions; the per-quality selection is in time order and
// interpolation between its epochs stays finite.
#include "fuzz_check.hpp"
#include "wns/gnss/pos_reader.hpp"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(wns::fuzz::as_text(data, size));
  const wns::gnss::PosFile f = wns::gnss::parse_pos(in, "fuzz.pos");
  const long lines = wns::fuzz::line_count(data, size);

  for (const wns::gnss::PosEpoch& e : f.epochs) {
    WNS_FUZZ_CHECK(wns::fuzz::is_normal_gps_time(e.time));
    WNS_FUZZ_CHECK(std::isfinite(e.position.lat_rad) && std::isfinite(e.position.lon_rad) &&
                   std::isfinite(e.position.height_m));
  }
  for (const wns::gnss::ParseError& e : f.errors) {
    WNS_FUZZ_CHECK(e.line >= 0 && e.line <= lines + 1);
    WNS_FUZZ_CHECK(!e.message.empty());
  }
  std::size_t selected = 0;
  for (int quality : {1, 2, 5}) {
    const auto epochs = wns::gnss::epochs_with_quality(f, quality);
    selected += epochs.size();
    for (std::size_t k = 0; k < epochs.size(); ++k) {
      WNS_FUZZ_CHECK(epochs[k].quality == quality);
      if (k > 0) WNS_FUZZ_CHECK(wns::gnss::seconds_between(epochs[k].time, epochs[k - 1].time) >= 0.0);
    }
    if (epochs.size() >= 2) {
      const wns::gnss::GpsTime mid =
          wns::gnss::add_seconds(epochs[0].time, 0.5 * wns::gnss::seconds_between(epochs[1].time, epochs[0].time));
      if (const auto p = wns::gnss::interpolate_pos(epochs, mid, 1e9)) {
        WNS_FUZZ_CHECK(std::isfinite(p->lat_rad) && std::isfinite(p->lon_rad) && std::isfinite(p->height_m));
      }
    }
  }
  WNS_FUZZ_CHECK(selected <= f.epochs.size());
  return 0;
}
