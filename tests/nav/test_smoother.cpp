// The RTS smoother's algebra against the batch solution of a linear Gaussian
// model, and its file store against its memory store.
#include "wns/nav/smoother.hpp"
#include "wns/nav/smoother_file.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <random>

using namespace wns::nav;

namespace {

constexpr int kAugmented = 2;
constexpr int kN = kStateSize + kAugmented;
using VecN = Eigen::Matrix<double, kN, 1>;
using MatN = Eigen::Matrix<double, kN, kN>;

// A node whose error_between() with another is the plain difference of their vectors:
// the compensated step length and gyro bias count with the opposite sign (smoother.hpp).
SmootherNode node_of(const VecN& v, const MatN& p) {
  SmootherNode n;
  n.nominal.d_ne_m = v.segment<2>(kDn);
  n.nominal.v_ne_mps = v.segment<2>(kVn);
  n.nominal.heading_rad = v(kPsi);
  n.nominal.step_length_correction_m = -v(kL);
  n.nominal.gyro_bias_radps = -v(kEps);
  n.nominal.clock_bias_m = v(kCb);
  n.nominal.clock_drift_mps = v(kCd);
  n.augmented = v.tail<kAugmented>();
  n.covariance = p;
  return n;
}

VecN vector_of(const SmootherNode& n) {
  VecN v;
  v << n.nominal.d_ne_m, n.nominal.v_ne_mps, n.nominal.heading_rad, -n.nominal.step_length_correction_m,
      -n.nominal.gyro_bias_radps, n.nominal.clock_bias_m, n.nominal.clock_drift_mps, n.augmented;
  return v;
}

MatN random_spd(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> g(0.0, 1.0);
  MatN a;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) a(i, j) = g(rng);
  return scale * (a * a.transpose() / kN + 0.1 * MatN::Identity());
}

// x_k+1 = Phi x_k + w (Phi: a 9 x 9 block and a diagonal, as the filter's), z_k = H x_k + v
// at every node but the first: the forward Kalman filter with its records, and the batch
// (all-nodes least squares) solution of the same data.
struct LinearWalk {
  Mat9 phi9;
  Eigen::VectorXd a;
  MatN phi, q, p0;
  Eigen::Matrix<double, 3, kN> h;
  Eigen::Matrix3d r;
  VecN m0;
  std::vector<Eigen::Vector3d> z;  // z[k] at node k + 1
};

LinearWalk make_walk(int steps, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  LinearWalk w;
  w.phi9 = Mat9::Identity();
  for (int i = 0; i < kStateSize; ++i)
    for (int j = 0; j < kStateSize; ++j) w.phi9(i, j) += 0.1 * g(rng);
  w.a = Eigen::Vector2d(0.9, 1.0);
  w.phi.setZero();
  w.phi.topLeftCorner<kStateSize, kStateSize>() = w.phi9;
  w.phi.bottomRightCorner<kAugmented, kAugmented>() = w.a.asDiagonal();
  w.q = random_spd(rng, 0.01);
  w.p0 = random_spd(rng, 1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < kN; ++j) w.h(i, j) = g(rng);
  w.r = Eigen::Vector3d(0.2, 0.5, 1.0).asDiagonal();
  for (int i = 0; i < kN; ++i) w.m0(i) = g(rng);
  VecN x = w.m0 + w.p0.llt().matrixL() * VecN::NullaryExpr([&] { return g(rng); });
  const MatN lq = w.q.llt().matrixL();
  for (int k = 0; k < steps; ++k) {
    x = w.phi * x + lq * VecN::NullaryExpr([&] { return g(rng); });
    w.z.push_back(w.h * x + w.r.cwiseSqrt() * Eigen::Vector3d::NullaryExpr([&] { return g(rng); }));
  }
  return w;
}

SmootherNode forward(const LinearWalk& w, SmootherStore& store) {
  VecN x = w.m0;
  MatN p = w.p0;
  for (const Eigen::Vector3d& z : w.z) {
    const SmootherNode filtered = node_of(x, p);
    x = w.phi * x;
    p = w.phi * p * w.phi.transpose() + w.q;
    EXPECT_EQ(store.push(transition_record(filtered, w.phi9, w.a, node_of(x, p))), "");
    const Eigen::Matrix3d s = w.h * p * w.h.transpose() + w.r;
    const Eigen::Matrix<double, kN, 3> k = p * w.h.transpose() * s.inverse();
    x += k * (z - w.h * x);
    p = (MatN::Identity() - k * w.h) * p;
    p = 0.5 * (p + p.transpose());
  }
  return node_of(x, p);
}

// The information matrix and vector of all nodes together; their solution is the smoothed track.
void batch(const LinearWalk& w, Eigen::VectorXd& mean, Eigen::MatrixXd& cov) {
  const int nodes = static_cast<int>(w.z.size()) + 1;
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(nodes * kN, nodes * kN);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nodes * kN);
  const MatN p0i = w.p0.inverse();
  const MatN qi = w.q.inverse();
  const Eigen::Matrix3d ri = w.r.inverse();
  info.topLeftCorner<kN, kN>() += p0i;
  b.head<kN>() += p0i * w.m0;
  for (int k = 0; k + 1 < nodes; ++k) {
    // (x_k+1 - Phi x_k)^T Q^-1 (x_k+1 - Phi x_k)
    info.block<kN, kN>(k * kN, k * kN) += w.phi.transpose() * qi * w.phi;
    info.block<kN, kN>(k * kN, (k + 1) * kN) -= w.phi.transpose() * qi;
    info.block<kN, kN>((k + 1) * kN, k * kN) -= qi * w.phi;
    info.block<kN, kN>((k + 1) * kN, (k + 1) * kN) += qi + w.h.transpose() * ri * w.h;
    b.segment<kN>((k + 1) * kN) += w.h.transpose() * ri * w.z[static_cast<std::size_t>(k)];
  }
  cov = info.inverse();
  mean = cov * b;
}

}  // namespace

TEST(Smoother, GivesTheBatchSolutionOfALinearGaussianWalk) {
  std::mt19937_64 rng(20021031);
  const LinearWalk w = make_walk(25, rng);
  MemorySmootherStore store;
  const SmootherNode last = forward(w, store);
  ASSERT_EQ(store.size(), 25u);
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  batch(w, mean, cov);
  std::vector<SmoothedNode> out;
  const SmootherRun run = smooth(store, last, [&](const SmoothedNode& s) { out.push_back(s); });
  ASSERT_TRUE(run.ok) << run.error;
  ASSERT_EQ(run.nodes, 26u);
  for (const SmoothedNode& s : out) {
    const auto k = static_cast<Eigen::Index>(s.index);
    const VecN expected = mean.segment<kN>(k * kN);
    EXPECT_LT((vector_of(s.node) - expected).norm(), 1e-8 * (1.0 + expected.norm())) << "node " << k;
    const MatN expected_cov = cov.block<kN, kN>(k * kN, k * kN);
    EXPECT_LT((s.node.covariance - expected_cov).norm(), 1e-8 * expected_cov.norm()) << "node " << k;
  }
  // The smoother's gain of the last step is not trivial: node 0 moved away from its filtered value.
  EXPECT_GT((vector_of(out.back().node) - w.m0).norm(), 0.1);
}

TEST(Smoother, AFileStoreGivesTheSameRecordsAsMemoryBitForBit) {
  std::mt19937_64 rng(7);
  const LinearWalk w = make_walk(40, rng);
  MemorySmootherStore memory;
  FileSmootherStore file;
  ASSERT_TRUE(file.ok()) << file.open_error();
  const SmootherNode last = forward(w, memory);
  forward(w, file);
  ASSERT_EQ(file.size(), memory.size());
  EXPECT_EQ(file.bytes(), 40u * (8u + 8u * (26u + 4u + 121u + 66u)));
  std::vector<SmoothedNode> a, b;
  ASSERT_TRUE(smooth(memory, last, [&](const SmoothedNode& s) { a.push_back(s); }).ok);
  ASSERT_TRUE(smooth(file, last, [&](const SmoothedNode& s) { b.push_back(s); }).ok);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(vector_of(a[i].node), vector_of(b[i].node));
    EXPECT_EQ(a[i].node.covariance, b[i].node.covariance);
  }
  SmootherRecord r;
  EXPECT_NE(file.read(40, r), "");
  EXPECT_NE(file.push(r), "") << "a record after reading began";
}

TEST(Smoother, ARecordOfAnotherStateSizeIsAnErrorNamingIt) {
  std::mt19937_64 rng(3);
  const LinearWalk w = make_walk(3, rng);
  MemorySmootherStore store;
  SmootherNode last = forward(w, store);
  last.covariance = last.covariance.topLeftCorner<kStateSize, kStateSize>().eval();
  last.augmented.resize(0);
  const SmootherRun run = smooth(store, last, [](const SmoothedNode&) {});
  EXPECT_FALSE(run.ok);
  EXPECT_NE(run.error.find("smoother record 2"), std::string::npos) << run.error;
}

TEST(Smoother, AVectorStateGivesTheBatchSolutionToo) {
  std::mt19937_64 rng(11);
  const LinearWalk w = make_walk(20, rng);
  std::vector<VectorSmootherRecord> records;
  VecN x = w.m0;
  MatN p = w.p0;
  for (const Eigen::Vector3d& z : w.z) {
    const VecN xf = x;
    const MatN pf = p;
    x = w.phi * x;
    p = w.phi * p * w.phi.transpose() + w.q;
    records.push_back(vector_transition_record(xf, pf, w.phi, x, p));
    const Eigen::Matrix3d s = w.h * p * w.h.transpose() + w.r;
    const Eigen::Matrix<double, kN, 3> k = p * w.h.transpose() * s.inverse();
    x += k * (z - w.h * x);
    p = (MatN::Identity() - k * w.h) * p;
    p = (0.5 * (p + p.transpose())).eval();
  }
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
  batch(w, mean, cov);
  int nodes = 0;
  const SmootherRun run = smooth_vector(records, x, p, [&](const VectorSmoothedNode& s) {
    const auto k = static_cast<Eigen::Index>(s.index);
    const VecN expected = mean.segment<kN>(k * kN);
    const MatN expected_cov = cov.block<kN, kN>(k * kN, k * kN);
    EXPECT_LT((s.x - expected).norm(), 1e-8 * (1.0 + expected.norm())) << "node " << k;
    EXPECT_LT((s.covariance - expected_cov).norm(), 1e-8 * expected_cov.norm()) << "node " << k;
    ++nodes;
  });
  ASSERT_TRUE(run.ok) << run.error;
  EXPECT_EQ(nodes, 21);
}
