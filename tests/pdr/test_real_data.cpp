// Acceptance figures of the WNS front end on the real walks in tests/data.
// Thresholds are the issue's; nothing here is tuned per file.
#include "longmont_reference.hpp"
#include "wns/pdr/front_end.hpp"
#include "wns/pdr/io/imu_readers.hpp"
#include "wns/pdr/step_length_training.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace wns::pdr {
namespace {

const std::string kData = std::string(WNS_DATA_DIR) + "/";
const std::string kPdrData = std::string(WNS_PDR_TEST_DATA_DIR) + "/";

std::vector<double> read_reference_steps(const std::string& path) {
  std::vector<double> out;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') out.push_back(std::stod(line));
  return out;
}

struct Walk {
  std::string name;
  io::ImuLog log;
  std::vector<StepRecord> steps;
};

Walk run_file(const std::string& path, io::ImuFormat format, const StepLengthModel& model) {
  Walk w;
  w.name = std::filesystem::path(path).filename().string();
  std::string error;
  EXPECT_TRUE(io::read_imu_file(path, format, w.log, error)) << error;
  FrontEnd fe(FrontEndOptions{}, model);
  for (const ImuSample& s : w.log.samples) fe.process(s);
  fe.finish();
  w.steps = fe.take_steps();
  return w;
}

std::vector<std::string> files_in(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

struct CountErrors {
  double sum_abs_percent = 0.0;
  double worst_percent = 0.0;
};

CountErrors check_counts(const std::vector<std::string>& files, io::ImuFormat format, std::size_t expected_files) {
  const WeinbergModel model;
  EXPECT_EQ(files.size(), expected_files);
  double sum_abs = 0.0, worst = 0.0;
  for (const std::string& f : files) {
    const Walk w = run_file(f, format, model);
    EXPECT_TRUE(w.log.has_true_steps) << f;
    if (!w.log.has_true_steps) continue;
    const double err = 100.0 * (static_cast<double>(w.steps.size()) - w.log.true_steps) / w.log.true_steps;
    std::printf("  %-40s steps %4zu true %4.0f error %+6.2f %%\n", w.name.c_str(), w.steps.size(), w.log.true_steps,
                err);
    sum_abs += std::abs(err);
    worst = std::max(worst, std::abs(err));
    EXPECT_LE(std::abs(err), 8.0) << w.name;
  }
  std::printf("  mean absolute error %.2f %%, worst %.2f %%\n", sum_abs / files.size(), worst);
  return {sum_abs, worst};
}

TEST(RealData, StepCountsOfAllNavigineAndOxfordWalksAreWithinThreePercentOnAverage) {
  std::vector<std::string> nav = files_in(kData + "steps-navigine", ".log");
  std::vector<std::string> ox = files_in(kData + "steps-oxford", ".csv");
  const CountErrors a = check_counts(nav, io::ImuFormat::kNavigine, 7);
  const CountErrors b = check_counts(ox, io::ImuFormat::kOxford, 6);
  const double mae = (a.sum_abs_percent + b.sum_abs_percent) / 13.0;
  const double worst = std::max(a.worst_percent, b.worst_percent);
  std::printf("  all 13 files: mean absolute error %.2f %%, worst %.2f %%\n", mae, worst);
  EXPECT_LE(mae, 3.0);
  // Issue 11 item 7: the adaptive detector keeps the 13 walks within a 1 % mean
  // and a 3.5 % worst error.
  EXPECT_LE(mae, 1.0);
  EXPECT_LE(worst, 3.5);
}

TEST(RealData, NavigineMeanStepLengthFromModelsNotTrainedOnTheLogIsWithinEightPercent) {
  const WeinbergModel fallback;
  std::vector<TrainingWalk> walks;
  for (const std::string& f : files_in(kData + "steps-navigine", ".log")) {
    const Walk w = run_file(f, io::ImuFormat::kNavigine, fallback);
    TrainingWalk t;
    t.name = w.name;
    t.mean_step_length_m = w.log.true_mean_step_length_m;
    for (const StepRecord& s : w.steps) t.inputs.push_back(network_inputs(s.features));
    walks.push_back(t);
  }
  const LeaveOneOutReport rep = leave_one_out(walks, TrainingOptions{});
  for (const LeaveOneOutEntry& e : rep.entries)
    std::printf("  %-20s true %.3f m predicted %.3f m error %+6.2f %%\n", e.name.c_str(), e.true_m, e.predicted_m,
                e.error_percent);
  std::printf("  leave-one-out mean absolute error %.2f %%, worst %.2f %%\n", rep.mean_abs_error_percent,
              rep.max_abs_error_percent);
  EXPECT_LE(rep.mean_abs_error_percent, 8.0);
}

TEST(RealData, LongmontStandingStillBeforeAndAfterTheWalkCountsNoStep) {
  // The held device at rest in the walker's hand: the 10 s before the walk and
  // the 18 s after it (sensor noise and the hand's tremor only).
  const WeinbergModel model;
  io::ImuLog log;
  std::string error;
  ASSERT_TRUE(io::read_imu_file(kData + "walk-longmont-2025/imu_1730_sf.csv", io::ImuFormat::kLongmontImu, log, error))
      << error;
  const double t_first = log.samples.front().t_s;
  for (const auto& [from_s, to_s] : {std::pair{0.0, 10.2}, std::pair{115.0, 1e9}}) {
    FrontEnd fe(FrontEndOptions{}, model);
    std::size_t n = 0;
    for (const ImuSample& s : log.samples) {
      if (s.t_s - t_first < from_s || s.t_s - t_first > to_s) continue;
      fe.process(s);
      ++n;
    }
    fe.finish();
    ASSERT_GT(n, 1000u);
    EXPECT_EQ(fe.steps().size(), 0u) << "standing from " << from_s << " s";
  }
}

void write_plot(const std::vector<test::ReferenceEpoch>& ref, const std::vector<std::pair<double, double>>& track) {
  const std::string dir = WNS_PDR_PLOT_DIR;
  std::filesystem::create_directories(dir);
  {
    std::ofstream r(dir + "/longmont_reference.dat");
    for (const auto& e : ref)
      if (e.q == 1) r << e.e_m << " " << e.n_m << "\n";
    std::ofstream t(dir + "/longmont_dead_reckoning.dat");
    for (const auto& p : track) t << p.second << " " << p.first << "\n";
    std::ofstream g(dir + "/longmont_tracks.gp");
    g << "set terminal pngcairo size 900,800\nset output '" << dir << "/longmont_tracks.png'\n"
      << "set size ratio -1\nset xlabel 'east (m)'\nset ylabel 'north (m)'\nset grid\n"
      << "set title 'Longmont walk: RTK fixed reference vs WNS dead reckoning (step length calibrated on the first 30 s)'\n"
      << "plot '" << dir << "/longmont_reference.dat' w l lw 2 t 'RTK reference (Q=1)', '" << dir
      << "/longmont_dead_reckoning.dat' w lp pt 7 ps 0.4 t 'WNS dead reckoning'\n";
  }
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    const std::string cmd = "gnuplot " + dir + "/longmont_tracks.gp";
    if (std::system(cmd.c_str()) == 0) std::printf("  plot: %s/longmont_tracks.png\n", dir.c_str());
  }
}

TEST(RealData, LongmontDeadReckoningCalibratedOnTheFirstThirtySecondsTravelsTheReferenceDistance) {
  const std::string dir = kData + "walk-longmont-2025/";
  const WeinbergModel model;
  const Walk w = run_file(dir + "imu_1730_sf.csv", io::ImuFormat::kLongmontImu, model);
  const auto ref = test::read_pos(dir + "gnss_1730_sf.pos");
  std::vector<test::ReferenceEpoch> fixed;
  for (const auto& e : ref)
    if (e.q == 1) fixed.push_back(e);
  ASSERT_GT(fixed.size(), 100u);
  ASSERT_GT(w.steps.size(), 50u);

  // Clock offset found from the data (course vs integrated heading), not assumed.
  const test::Alignment al = test::align(fixed, w.steps, 30.0);
  std::printf("  steps %zu; clock offset imu - reference %.2f s (heading match %.2f)\n", w.steps.size(),
              al.time_offset_s, al.concentration);
  EXPECT_GT(al.concentration, 0.8);

  const double t0 = fixed.front().t_s, t1 = fixed.back().t_s;
  const double t_cal = t0 + 30.0;
  double dr_cal = 0.0, dr_all = 0.0;
  for (const StepRecord& s : w.steps) {
    const double t = s.event.t_s - al.time_offset_s;
    if (t >= t0 && t <= t_cal) dr_cal += s.event.length_m;
    if (t >= t0 && t <= t1) dr_all += s.event.length_m;
  }
  const double ref_cal = path_length_m(fixed, t0, t_cal);
  const double ref_all = path_length_m(fixed, t0, t1);
  ASSERT_GT(dr_cal, 0.0);
  const double scale = ref_cal / dr_cal;
  const double err = 100.0 * (scale * dr_all - ref_all) / ref_all;
  std::printf("  calibration: reference %.2f m / dead reckoning %.2f m over the first 30 s -> scale %.3f\n", ref_cal,
              dr_cal, scale);
  std::printf("  distance over the fixed span (%.0f s): reference %.2f m, dead reckoning %.2f m, error %+.2f %%\n",
              t1 - t0, ref_all, scale * dr_all, err);
  // Target: within 3 %. Measured -2.30 % with the adaptive detector (+5.83 %
  // before, with a quarter of the steps missed). The figure is sensitive: with
  // all the reference steps below and the same Weinberg model it would be about
  // -10 %, because the walker's steps in the calibration window (the start of
  // the walk) are 12 % shorter than the walk's mean, which the held device's
  // acceleration does not show.
  EXPECT_LE(std::abs(err), 3.0);

  // Step count against the offline reference steps (data/longmont_reference_steps.txt).
  const std::vector<double> ref_steps = read_reference_steps(kPdrData + "longmont_reference_steps.txt");
  ASSERT_GT(ref_steps.size(), 150u);
  std::size_t n_ref = 0, n_dr = 0;
  for (double t : ref_steps) n_ref += (t - al.time_offset_s >= t0 && t - al.time_offset_s <= t1) ? 1 : 0;
  for (const StepRecord& s : w.steps)
    n_dr += (s.event.t_s - al.time_offset_s >= t0 && s.event.t_s - al.time_offset_s <= t1) ? 1 : 0;
  std::size_t filled = 0;
  for (const StepRecord& s : w.steps) filled += s.filled ? 1 : 0;
  const double count_err = 100.0 * (static_cast<double>(w.steps.size()) - ref_steps.size()) / ref_steps.size();
  std::printf(
      "  steps: %zu of %zu reference steps over the walk (%+.2f %%, %zu filled); %zu of %zu over the fixed span\n",
      w.steps.size(), ref_steps.size(), count_err, filled, n_dr, n_ref);
  // No target stated. Measured -8.7 % (179 of 196, 8 of them filled; 149, -24 %, before): the
  // misses are at the start of the walk and in stretches where both steps of a
  // stride stay under half the signal's RMS. Guards the measured figure.
  EXPECT_LE(std::abs(count_err), 10.0);

  // Track: heading aligned over the walk, start at the reference position of the first step.
  std::vector<std::pair<double, double>> track;
  double n = 0.0, e = 0.0, sq = 0.0;
  int m = 0;
  bool started = false;
  for (const StepRecord& s : w.steps) {
    const double t = s.event.t_s - al.time_offset_s;
    if (t < t0 || t > t1) continue;
    if (!started) {
      test::position_at(fixed, t, n, e);
      started = true;
    } else {
      const double psi = s.heading_rad + al.heading_offset_rad;
      n += scale * s.event.length_m * std::cos(psi);
      e += scale * s.event.length_m * std::sin(psi);
    }
    track.emplace_back(n, e);
    double rn, re;
    if (test::position_at(fixed, t, rn, re)) {
      sq += (rn - n) * (rn - n) + (re - e) * (re - e);
      ++m;
    }
  }
  std::printf("  track: rms distance to the reference at the steps %.2f m (%d steps)\n", m ? std::sqrt(sq / m) : 0.0,
              m);
  write_plot(ref, track);
}

}  // namespace
}  // namespace wns::pdr
