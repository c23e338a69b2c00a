// Special functions the fits need: regularized incomplete gamma, chi-square quantiles, the
// Kolmogorov distribution's survival function.
#pragma once

namespace sizetopo::fit {

/// Regularized lower incomplete gamma P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0.
/// Series for x < a + 1, Legendre continued fraction otherwise (Abramowitz & Stegun 6.5.29, 6.5.31).
double regularized_gamma_p(double a, double x);

/// Quantile of the chi-square distribution with `dof` degrees of freedom: the x with
/// P(dof/2, x/2) = p, 0 < p < 1. Solved by bracketing and bisection to relative 1e-13.
double chi_square_quantile(double p, double dof);

/// Survival function of the Kolmogorov distribution, Q(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2)
/// (Kolmogorov 1933); used with Stephens' small-sample factor lambda = (sqrt n + 0.12 + 0.11/sqrt n) D.
double kolmogorov_survival(double lambda);

/// Standard normal quantile (inverse CDF), by bisection on erfc to relative 1e-14.
double normal_quantile(double p);

}  // namespace sizetopo::fit
