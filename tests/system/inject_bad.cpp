// Publishes one wearer's walk (run 0 of a scenario) with malformed and
// out-of-order samples mixed in, for the fusion's bad-input test.
// usage: inject_bad SCENARIO STEPS   (prints the expected counts)
#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"
#include "wns/sim/wearers.hpp"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <thread>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: inject_bad SCENARIO STEPS\n");
    return 2;
  }
  const wns::sim::Scenario s = wns::sim::load_scenario(argv[1]);
  const int n_steps = std::atoi(argv[2]);
  const auto wearers = wns::sim::simulated_wearers(s, 1, 0, s.seed, "bad");
  const wns::sim::RunData& d = wearers[0].data;
  wns::dds::DdsOptions options;
  options.profile_files = {WNS_QOS_FILE, WNS_LOOPBACK_FILE};
  wns::dds::Participant participant(options);
  auto* steps = participant.writer(wns::dds::topic::kSteps, wns::dds::step_type(), "event_writer");
  auto* gnss = participant.writer(wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_writer");
  // Writes only once the fusion's readers are matched (at most 60 s): on a
  // loaded machine discovery can take longer than any fixed wait, and steps
  // written before would reach the fusion only as far as the history goes.
  const auto matched = [](eprosima::fastdds::dds::DataWriter* w) {
    eprosima::fastdds::dds::PublicationMatchedStatus st;
    w->get_publication_matched_status(st);
    return st.current_count > 0;
  };
  for (int tenth = 0; !(matched(steps) && matched(gnss)); ++tenth) {
    if (tenth == 600) {
      std::fprintf(stderr, "inject_bad: no reader of the steps and epochs after 60 s\n");
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const std::string id = wearers[0].device_id;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::size_t j = 0;
  int bad_steps = 0;
  int bad_epochs = 0;
  for (int k = 0; k < n_steps; ++k) {
    const wns::nav::StepEvent& st = d.steps[static_cast<std::size_t>(k)];
    for (; j < d.epochs.size() && d.epochs[j].t_s <= st.t_s; ++j) {
      wns::msg::GnssEpoch e = wns::dds::to_msg(id, s.gps_week, j, d.epochs[j]);
      gnss->write(&e);
      if (j == 10) {  // a NaN pseudorange
        wns::msg::GnssEpoch bad = e;
        bad.satellites()[0].pseudorange_m(nan);
        gnss->write(&bad);
        ++bad_epochs;
      }
      if (j == 20) {  // a NaN time
        wns::msg::GnssEpoch bad = e;
        bad.t_s(nan);
        gnss->write(&bad);
        ++bad_epochs;
      }
    }
    wns::msg::StepEvent m = wns::dds::to_msg(id, s.gps_week, st);
    steps->write(&m);
    if (k == 30) {  // a NaN time
      wns::msg::StepEvent bad = m;
      bad.t_s(nan);
      steps->write(&bad);
      ++bad_steps;
    }
    if (k == 40) {  // a zero frequency
      wns::msg::StepEvent bad = m;
      bad.frequency_hz(0.0);
      steps->write(&bad);
      ++bad_steps;
    }
    if (k == 50) {  // an old step again: out of order
      wns::msg::StepEvent old = wns::dds::to_msg(id, s.gps_week, d.steps[45]);
      steps->write(&old);
      ++bad_steps;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    // Paced by the reader: never more unacknowledged samples than the
    // writers' history holds, however slowly a loaded machine lets it read.
    if (k % 16 == 15) {
      steps->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0));
      gnss->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0));
    }
  }
  steps->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0));
  gnss->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5.0));
  std::printf("good_steps %d bad_steps %d bad_epochs %d\n", n_steps, bad_steps, bad_epochs);
  return 0;
}
