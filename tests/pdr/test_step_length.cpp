#include "wns/pdr/io/network_json.hpp"
#include "wns/pdr/neural_step_length.hpp"
#include "wns/pdr/step_length_training.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace wns::pdr {
namespace {

NetworkWeights hand_network() {
  NetworkWeights w;
  w.input_mean = Eigen::Vector3d(2.0, 1.0, 1.0);
  w.input_scale = Eigen::Vector3d(0.5, 1.0, 2.0);
  w.w1.resize(2, 3);
  w.w1 << 1.0, 0.0, 0.0, 0.0, 1.0, -1.0;
  w.b1 = Eigen::Vector2d(0.0, 0.5);
  w.w2 = Eigen::Vector2d(0.2, -0.1);
  w.b2 = 0.7;
  return w;
}

TEST(NeuralStepLength, ForwardPassMatchesAHandComputedCase) {
  const NeuralStepLength net(hand_network());
  // x = ((2.5-2)/0.5, (2-1)/1, (3-1)/2) = (1, 1, 1)
  // h = (tanh(1), tanh(0.5 + 1 - 1)) ; l = 0.7 + 0.2 tanh(1) - 0.1 tanh(0.5)
  const double expected = 0.7 + 0.2 * std::tanh(1.0) - 0.1 * std::tanh(0.5);
  EXPECT_NEAR(net.forward(Eigen::Vector3d(2.5, 2.0, 3.0)), expected, 1e-12);
}

TEST(NeuralStepLength, InputsAreFrequencyStdAndQuarterRootOfPeakToPeak) {
  StepFeatures f;
  f.frequency_hz = 1.8;
  f.variance_m2ps4 = 4.0;
  f.peak_to_peak_mps2 = 16.0;
  EXPECT_TRUE(network_inputs(f).isApprox(Eigen::Vector3d(1.8, 2.0, 2.0)));
}

TEST(WeinbergModel, IsKTimesTheQuarterRootOfPeakToPeak) {
  StepFeatures f;
  f.peak_to_peak_mps2 = 16.0;
  EXPECT_DOUBLE_EQ(WeinbergModel(0.5).length_m(f), 1.0);
  EXPECT_DOUBLE_EQ(ScaledModel(WeinbergModel(0.5), 1.1).length_m(f), 1.1);
  f.frequency_hz = 2.0;
  EXPECT_DOUBLE_EQ(FrequencyLinearModel(0.3, 0.2).length_m(f), 0.7);
}

TEST(NetworkJson, RoundTripsTheWeights) {
  const std::string path = ::testing::TempDir() + "wns_pdr_net.json";
  std::string error;
  ASSERT_TRUE(io::write_network_json(path, hand_network(), error)) << error;
  NetworkWeights back;
  ASSERT_TRUE(io::read_network_json(path, back, error)) << error;
  EXPECT_NEAR(NeuralStepLength(back).forward(Eigen::Vector3d(2.5, 2.0, 3.0)),
              NeuralStepLength(hand_network()).forward(Eigen::Vector3d(2.5, 2.0, 3.0)), 1e-12);
  std::remove(path.c_str());
}

TEST(NetworkJson, NamesTheBadKey) {
  const std::string path = ::testing::TempDir() + "wns_pdr_bad.json";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("{\"format\": \"wns-pdr-network/1\", \"input_mean\": [0, 0], \"input_scale\": [1, 1, 1]}", f);
  std::fclose(f);
  NetworkWeights w;
  std::string error;
  EXPECT_FALSE(io::read_network_json(path, w, error));
  EXPECT_NE(error.find("input_mean"), std::string::npos) << error;
  std::remove(path.c_str());
}

/// Walks whose true length is a known function of the inputs.
std::vector<TrainingWalk> synthetic_walks() {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<TrainingWalk> walks;
  for (int w = 0; w < 8; ++w) {
    TrainingWalk walk;
    walk.name = "walk" + std::to_string(w);
    const double f = 1.3 + 0.12 * w;
    double sum = 0.0;
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d x(f + noise(rng), 1.0 + 0.1 * w + noise(rng), 1.2 + noise(rng));
      walk.inputs.push_back(x);
      sum += 0.2 + 0.35 * x(0);
    }
    walk.mean_step_length_m = sum / 50.0;
    walks.push_back(walk);
  }
  return walks;
}

TEST(StepLengthTraining, FitsWalksOfKnownLength) {
  const TrainingResult r = train_network(synthetic_walks(), TrainingOptions{});
  EXPECT_TRUE(r.weights.valid());
  EXPECT_LT(r.rms_relative_error, 0.03);
}

TEST(StepLengthTraining, LeaveOneOutPredictsUnseenWalks) {
  const LeaveOneOutReport rep = leave_one_out(synthetic_walks(), TrainingOptions{});
  ASSERT_EQ(rep.entries.size(), 8u);
  EXPECT_LT(rep.mean_abs_error_percent, 5.0);
}

TEST(StepLengthTraining, MoreIterationsLowerTheLoss) {
  TrainingOptions few, many;
  few.iterations = 50;
  many.iterations = 2000;
  EXPECT_LT(train_network(synthetic_walks(), many).final_loss, train_network(synthetic_walks(), few).final_loss);
}

}  // namespace
}  // namespace wns::pdr
