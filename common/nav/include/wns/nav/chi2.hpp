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

/// Chi-square quantile for dof degrees of freedom at probability p: exact
/// for 1 and 2 degrees of freedom (the two functions above), the
/// Wilson-Hilferty cube (Johnson, Kotz and Balakrishnan, "Continuous
/// Univariate Distributions" vol. 1, 18.5) above, within 1 % from 3 degrees
/// of freedom and closer as they grow. The test of the weighted residuals of
/// single point and the innovation gates of the filters use this one module.
double chi2_quantile(int dof, double p);

}  // namespace wns::nav
