// Publisher of the recording benchmark (run_record_bench.sh): N wearers at
// `rate` times their live rates on the project's four data topics: IMU
// batches of 10 samples at 10 Hz (100 Hz sensors), steps at 2 Hz, epochs of
// 8 satellites at 1 Hz, poses at 2 Hz. Prints one JSON line with what it sent.
//   bench_record_publisher --wearers N --rate R --seconds S
#include "wns/dds/convert.hpp"
#include "wns/dds/participant.hpp"

#include "wnsPubSubTypes.h"

#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  int wearers = 100;
  double rate = 10.0;
  double seconds = 20.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--wearers") wearers = std::atoi(argv[i + 1]);
    if (a == "--rate") rate = std::atof(argv[i + 1]);
    if (a == "--seconds") seconds = std::atof(argv[i + 1]);
  }
  wns::dds::DdsOptions o;
  o.profile_files = {WNS_QOS_FILE, WNS_LOOPBACK_FILE};
  wns::dds::Participant p(o);
  fdds::DataWriter* imu = p.writer(wns::dds::topic::kImu, wns::dds::imu_type(), "imu_writer");
  fdds::DataWriter* steps = p.writer(wns::dds::topic::kSteps, wns::dds::step_type(), "event_writer");
  fdds::DataWriter* gnss = p.writer(wns::dds::topic::kGnss, wns::dds::gnss_type(), "event_writer");
  fdds::DataWriter* poses = p.writer(wns::dds::topic::kPose, wns::dds::pose_type(), "pose_writer");
  // Sends once the recorder's readers are matched on all four topics (at most
  // 60 s): a best-effort sample written before is lost to no reader, which is
  // not the recorder's loss.
  const auto matched = [](fdds::DataWriter* w) {
    fdds::PublicationMatchedStatus st;
    w->get_publication_matched_status(st);
    return st.current_count > 0;
  };
  for (int tenth = 0; !(matched(imu) && matched(steps) && matched(gnss) && matched(poses)); ++tenth) {
    if (tenth == 600) {
      std::fprintf(stderr, "bench_record_publisher: no recorder matched after 60 s\n");
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  // Ticks of 0.1 s of data time: per wearer one IMU batch, every 5th tick a
  // step and a pose, every 10th an epoch; the tick period is 0.1 s / rate.
  const auto period = std::chrono::duration<double>(0.1 / rate);
  const long ticks = static_cast<long>(seconds * 10.0 * rate);
  std::vector<std::string> ids;
  for (int w = 0; w < wearers; ++w) ids.push_back("bench-" + std::to_string(1000 + w).substr(1));
  unsigned long long sent_imu = 0, sent_steps = 0, sent_epochs = 0, sent_poses = 0, failed = 0;
  const auto start = Clock::now();
  for (long k = 0; k < ticks; ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(period * k));
    const double t = 345600.0 + 0.1 * static_cast<double>(k);
    for (int w = 0; w < wearers; ++w) {
      wns::msg::ImuBatch b;
      b.device_id(ids[w]);
      b.batch_number(static_cast<unsigned long long>(k));
      b.gps_week(2100);
      b.samples().resize(10);
      for (int s = 0; s < 10; ++s) {
        b.samples()[s].t_s(t + 0.01 * s);
        b.samples()[s].accel_mps2({0.1 * s, 0.2, -9.81});
        b.samples()[s].has_gyro(true);
        b.samples()[s].gyro_radps({0.001, -0.002, 0.01 * w});
      }
      if (imu->write(&b)) ++sent_imu;
      else ++failed;
      if (k % 5 == 0) {
        wns::msg::StepEvent st;
        st.device_id(ids[w]);
        st.gps_week(2100);
        st.t_s(t);
        st.index(static_cast<unsigned long long>(k / 5 + 1));
        st.frequency_hz(2.0);
        st.length_m(0.7);
        if (steps->write(&st)) ++sent_steps;
        else ++failed;
        wns::msg::NavPose ps;
        ps.device_id(ids[w]);
        ps.gps_week(2100);
        ps.t_s(t);
        ps.step_index(static_cast<unsigned long long>(k / 5 + 1));
        ps.latitude_deg(37.6 + 1e-6 * k);
        ps.longitude_deg(127.0 + 1e-4 * w);
        if (poses->write(&ps)) ++sent_poses;
        else ++failed;
      }
      if (k % 10 == 0) {
        wns::msg::GnssEpoch e;
        e.device_id(ids[w]);
        e.gps_week(2100);
        e.t_s(t);
        e.epoch_number(static_cast<unsigned long long>(k / 10));
        e.satellites().resize(8);
        for (int s = 0; s < 8; ++s) {
          e.satellites()[s].system('G');
          e.satellites()[s].prn(static_cast<unsigned short>(s + 1));
          e.satellites()[s].pseudorange_m(2.2e7 + 1000.0 * s);
          e.satellites()[s].sat_position_ecef_m({1.5e7, 1.0e7 * s, 2.0e7});
        }
        if (gnss->write(&e)) ++sent_epochs;
        else ++failed;
      }
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::seconds(2));  // let the reliable writers be acknowledged
  std::printf("{\"wearers\":%d,\"rate\":%.1f,\"seconds\":%.3f,\"sent_imu\":%llu,\"sent_steps\":%llu,"
              "\"sent_epochs\":%llu,\"sent_poses\":%llu,\"write_failures\":%llu}\n",
              wearers, rate, elapsed, sent_imu, sent_steps, sent_epochs, sent_poses, failed);
  return 0;
}
