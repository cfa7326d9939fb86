#include "wns/pdr/step_length_training.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace wns::pdr {
namespace {

/// Parameters packed in one vector: W1 (row-major), b1, w2, b2.
struct Layout {
  int h;
  int w1() const { return 0; }
  int b1() const { return h * kNetworkInputs; }
  int w2() const { return b1() + h; }
  int b2() const { return w2() + h; }
  int size() const { return b2() + 1; }
};

NetworkWeights unpack(const Eigen::VectorXd& p, const Layout& L, const Eigen::Vector3d& mean,
                      const Eigen::Vector3d& scale) {
  NetworkWeights w;
  w.input_mean = mean;
  w.input_scale = scale;
  w.w1.resize(L.h, kNetworkInputs);
  for (int j = 0; j < L.h; ++j)
    for (int i = 0; i < kNetworkInputs; ++i) w.w1(j, i) = p(L.w1() + j * kNetworkInputs + i);
  w.b1 = p.segment(L.b1(), L.h);
  w.w2 = p.segment(L.w2(), L.h);
  w.b2 = p(L.b2());
  return w;
}

/// Loss and gradient over normalized inputs.
double loss_and_gradient(const Eigen::VectorXd& p, const Layout& L, const std::vector<std::vector<Eigen::Vector3d>>& x,
                         const std::vector<double>& target, double decay, Eigen::VectorXd& grad) {
  grad.setZero(L.size());
  double loss = 0.0;
  Eigen::VectorXd g_walk(L.size());
  Eigen::VectorXd hidden(L.h);
  const double n_walks = static_cast<double>(x.size());
  for (std::size_t w = 0; w < x.size(); ++w) {
    g_walk.setZero();
    double mean = 0.0;
    const double inv_n = 1.0 / static_cast<double>(x[w].size());
    for (const Eigen::Vector3d& xi : x[w]) {
      double out = p(L.b2());
      for (int j = 0; j < L.h; ++j) {
        double a = p(L.b1() + j);
        for (int i = 0; i < kNetworkInputs; ++i) a += p(L.w1() + j * kNetworkInputs + i) * xi(i);
        hidden(j) = std::tanh(a);
        out += p(L.w2() + j) * hidden(j);
      }
      mean += out * inv_n;
      // d out / d params
      g_walk(L.b2()) += inv_n;
      for (int j = 0; j < L.h; ++j) {
        g_walk(L.w2() + j) += hidden(j) * inv_n;
        const double da = p(L.w2() + j) * (1.0 - hidden(j) * hidden(j)) * inv_n;
        g_walk(L.b1() + j) += da;
        for (int i = 0; i < kNetworkInputs; ++i) g_walk(L.w1() + j * kNetworkInputs + i) += da * xi(i);
      }
    }
    const double r = (mean - target[w]) / target[w];
    loss += r * r / n_walks;
    grad += (2.0 * r / target[w] / n_walks) * g_walk;
  }
  for (int k = 0; k < L.b1(); ++k) {
    loss += decay * p(k) * p(k);
    grad(k) += 2.0 * decay * p(k);
  }
  for (int k = L.w2(); k < L.b2(); ++k) {
    loss += decay * p(k) * p(k);
    grad(k) += 2.0 * decay * p(k);
  }
  return loss;
}

}  // namespace

double mean_predicted_length_m(const NeuralStepLength& net, const TrainingWalk& walk) {
  if (walk.inputs.empty()) return 0.0;
  double sum = 0.0;
  for (const Eigen::Vector3d& x : walk.inputs) sum += net.forward(x);
  return sum / static_cast<double>(walk.inputs.size());
}

TrainingResult train_network(const std::vector<TrainingWalk>& walks_in, const TrainingOptions& opt) {
  std::vector<const TrainingWalk*> walks;
  for (const TrainingWalk& w : walks_in)
    if (!w.inputs.empty() && w.mean_step_length_m > 0.0) walks.push_back(&w);
  const Layout L{std::max(1, opt.hidden)};
  TrainingResult result;

  // Input normalization from all training steps.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
  double n = 0.0, target_mean = 0.0;
  for (const TrainingWalk* w : walks) {
    for (const Eigen::Vector3d& x : w->inputs) {
      mean += x;
      sq += x.cwiseProduct(x);
      n += 1.0;
    }
    target_mean += w->mean_step_length_m;
  }
  if (walks.empty() || n == 0.0) {
    result.weights = unpack(Eigen::VectorXd::Zero(L.size()), L, mean, Eigen::Vector3d::Ones());
    return result;
  }
  mean /= n;
  target_mean /= static_cast<double>(walks.size());
  Eigen::Vector3d scale = (sq / n - mean.cwiseProduct(mean)).cwiseMax(0.0).cwiseSqrt();
  for (int i = 0; i < kNetworkInputs; ++i)
    if (!(scale(i) > 1e-9)) scale(i) = 1.0;

  std::vector<std::vector<Eigen::Vector3d>> x;
  std::vector<double> target;
  for (const TrainingWalk* w : walks) {
    x.emplace_back();
    for (const Eigen::Vector3d& xi : w->inputs) x.back().push_back((xi - mean).cwiseQuotient(scale));
    target.push_back(w->mean_step_length_m);
  }

  std::mt19937 rng(opt.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(L.size());
  for (int k = 0; k < L.b1(); ++k) p(k) = 0.5 * normal(rng);
  for (int k = L.w2(); k < L.b2(); ++k) p(k) = 0.05 * normal(rng);
  p(L.b2()) = target_mean;

  // Adam.
  const double beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
  Eigen::VectorXd m = Eigen::VectorXd::Zero(L.size()), v = Eigen::VectorXd::Zero(L.size()), g;
  for (int it = 1; it <= opt.iterations; ++it) {
    loss_and_gradient(p, L, x, target, opt.weight_decay, g);
    m = beta1 * m + (1.0 - beta1) * g;
    v = beta2 * v + (1.0 - beta2) * g.cwiseProduct(g);
    const double c1 = 1.0 - std::pow(beta1, it), c2 = 1.0 - std::pow(beta2, it);
    p.array() -= opt.learning_rate * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
  }
  result.weights = unpack(p, L, mean, scale);
  result.final_loss = loss_and_gradient(p, L, x, target, opt.weight_decay, g);
  const NeuralStepLength net(result.weights);
  double ss = 0.0;
  for (const TrainingWalk* w : walks) {
    const double r = (mean_predicted_length_m(net, *w) - w->mean_step_length_m) / w->mean_step_length_m;
    ss += r * r;
  }
  result.rms_relative_error = std::sqrt(ss / static_cast<double>(walks.size()));
  return result;
}

LeaveOneOutReport leave_one_out(const std::vector<TrainingWalk>& walks, const TrainingOptions& opt) {
  LeaveOneOutReport report;
  for (std::size_t k = 0; k < walks.size(); ++k) {
    std::vector<TrainingWalk> train;
    for (std::size_t j = 0; j < walks.size(); ++j)
      if (j != k) train.push_back(walks[j]);
    const NeuralStepLength net(train_network(train, opt).weights);
    LeaveOneOutEntry e;
    e.name = walks[k].name;
    e.true_m = walks[k].mean_step_length_m;
    e.predicted_m = mean_predicted_length_m(net, walks[k]);
    e.error_percent = e.true_m > 0.0 ? 100.0 * (e.predicted_m - e.true_m) / e.true_m : 0.0;
    report.entries.push_back(e);
  }
  for (const LeaveOneOutEntry& e : report.entries) {
    report.mean_abs_error_percent += std::abs(e.error_percent);
    report.max_abs_error_percent = std::max(report.max_abs_error_percent, std::abs(e.error_percent));
  }
  if (!report.entries.empty()) report.mean_abs_error_percent /= static_cast<double>(report.entries.size());
  return report;
}

}  // namespace wns::pdr
