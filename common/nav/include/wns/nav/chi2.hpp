// Quantiles for innovation gates.
#pragma once

namespace wns::nav {

/// Standard normal quantile Phi^-1(p), 0 < p < 1 (Acklam's rational
/// approximation refined by one Halley step: |error| < 1e-12).
double normal_quantile(double p);

/// Chi-square quantile with 1 degree of freedom: the gate a single
/// pseudorange innovation must pass with false-alarm probability alpha is
/// z^2 / S <= chi2_1(1 - alpha) = (Phi^-1(1 - alpha/2))^2.
double chi2_1dof_threshold(double alpha);

/// Chi-square quantile with 2 degrees of freedom: -2 ln(alpha), exact.
double chi2_2dof_threshold(double alpha);

}  // namespace wns::nav
