// The noise of one kind of measurement (a receiver's codes, or its
// pseudorange rates) learned from the filter's own innovations: the factor
// alpha of R = alpha R0, where R0 is the nominal variance of each
// measurement (its elevation weighting kept). Covariance matching (Mehra,
// "Approaches to adaptive filtering", IEEE TAC 17(5), 1972) on the
// innovations, with each one's weight capped so that a fault cannot set it.
//
// (N1) A filter whose model holds gives each innovation nu with
//      nu ~ N(0, S),  S = h P h' + alpha R0,
// so u = nu^2 / S is chi-square with 1 degree of freedom, and u capped at
// c has the mean
//      E[min(u, c)] = P(chi2_3 <= c) + c P(chi2_1 > c)
//                   = erf(sqrt(c/2)) - sqrt(2c/pi) e^(-c/2) + c erfc(sqrt(c/2))
// (x f_1(x) = f_3(x) for the chi-square densities): 0.998 for the gate's
// c = 10.83 (false alarm 1e-3).
// (N2) alpha solves the likelihood equation of the last `window` samples,
// d/d alpha sum_i (ln S_i + nu_i^2 / S_i) = 0, with each u_i capped:
//      sum_i w_i (min(u_i, c) - E[min(u, c)]) = 0,  w_i = alpha R0_i / S_i,
// by a fixed-point iteration (noise_scale.cpp). A sample whose innovation
// is mostly the state's uncertainty (a state just reset, a velocity the
// process noise has loosened) has a small w_i: it says little about R.
// The mean, not the median, of u: a phone's code errors have heavier tails
// than a normal's, and a median would give their core's variance.
// Until min_samples are in, alpha is 1 (the nominal model) within its range.
#pragma once

#include <deque>
#include <string>

namespace wns::nav {

struct NoiseScaleOptions {
  int window = 300;         ///< samples kept: a phone's 6 satellites give 50 epochs, about a minute
  int min_samples = 20;     ///< alpha stays 1 (within its range) until this many
  double cap = 10.827566;   ///< c of (N1): the 1-dof chi-square quantile of the gates' 1e-3 false alarm
  double min_scale = 0.01;  ///< alpha's range: by default a sigma between a tenth and ten times the nominal
  double max_scale = 100.0;
};

/// Empty when usable, else what is wrong, naming the field.
std::string validate(const NoiseScaleOptions& o);

/// (N1) E[min(u, c)] for u chi-square with 1 degree of freedom.
double capped_chi2_1dof_mean(double c);

class NoiseScale {
 public:
  explicit NoiseScale(const NoiseScaleOptions& options = {});
  /// One innovation before its update: nu, h P h' and R0.
  void add(double innovation, double predicted_variance, double nominal_variance);
  /// (N2) over the samples now in the window.
  void refresh();
  /// alpha: multiplies R0.
  double scale() const { return scale_; }
  int samples() const { return static_cast<int>(samples_.size()); }
  /// alpha reached min_scale or max_scale at the last refresh.
  bool at_limit() const { return at_limit_; }

 private:
  struct Sample {
    double nu2;
    double hph;
    double r0;
  };
  /// sum w_i min(u_i, c) / sum w_i at alpha.
  double capped_mean(double alpha) const;
  NoiseScaleOptions o_;
  double target_;  ///< E[min(u, c)]
  std::deque<Sample> samples_;
  double scale_ = 1.0;
  bool at_limit_ = false;
};

}  // namespace wns::nav
