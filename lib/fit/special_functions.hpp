// Special functions the fits need: regularized incomplete gamma, chi-square, normal and Student's
// t quantiles, the Kolmogorov distribution's survival function.
#pragma once

namespace sizetopo::fit {

/// Regularized lower incomplete gamma P(a, x) = gamma(a, x) / Gamma(a), a > 0, x >= 0
/// (boost::math::gamma_p; Abramowitz & Stegun 6.5.1).
double regularized_gamma_p(double a, double x);

/// Quantile of the chi-square distribution with `dof` degrees of freedom: the x with
/// P(dof/2, x/2) = p, 0 < p < 1 (boost::math::quantile of chi_squared_distribution: accurate
/// to a few ulp also at the 2n ~ 1e5 degrees of freedom of fit_rayleigh's interval).
double chi_square_quantile(double p, double dof);

/// Survival function of the chi-square distribution, P(X > x) at `dof` > 0 degrees of freedom, x >= 0
/// (boost::math::cdf of the complement: accurate where it is tiny, unlike 1 − P).
double chi_square_survival(double x, double dof);

/// Survival function of the Kolmogorov distribution, Q(lambda) = 2 sum_k (-1)^(k-1) exp(-2 k^2 lambda^2)
/// (Kolmogorov 1933); used with Stephens' small-sample factor lambda = (sqrt n + 0.12 + 0.11/sqrt n) D.
double kolmogorov_survival(double lambda);

/// Standard normal quantile (inverse CDF; boost::math::quantile of normal_distribution).
double normal_quantile(double p);

/// Quantile of Student's t distribution with `dof` > 0 degrees of freedom (boost::math::quantile
/// of students_t_distribution; real dof for Welch–Satterthwaite).
double students_t_quantile(double p, double dof);

}  // namespace sizetopo::fit
