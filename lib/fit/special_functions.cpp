// Regularized incomplete gamma, chi-square and normal quantiles, Kolmogorov survival function.
#include "fit/special_functions.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include "core/error.hpp"

namespace sizetopo::fit {

namespace {
// Series P(a,x) = x^a e^-x / Gamma(a+1) * sum_n x^n / ((a+1)...(a+n))   (A&S 6.5.29).
double gamma_p_series(double a, double x) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000; ++n) {
        term *= x / (a + n);
        sum += term;
        if (std::fabs(term) < std::fabs(sum) * 1e-16) break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}
// Continued fraction for Q(a,x) = 1 - P(a,x), evaluated by the modified Lentz method (A&S 6.5.31).
double gamma_q_fraction(double a, double x) {
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 100000; ++i) {
        const double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::fabs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        const double delta = d * c;
        h *= delta;
        if (std::fabs(delta - 1.0) < 1e-16) break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}
// Bisection of a monotone increasing f on [lo, hi] for f(x) = target.
template <class F>
double bisect_increasing(F f, double target, double lo, double hi) {
    for (int i = 0; i < 400 && hi - lo > 1e-14 * std::max(1.0, std::fabs(hi)); ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

double regularized_gamma_p(double a, double x) {
    if (!(a > 0.0) || !(x >= 0.0)) internal_error("regularized_gamma_p: needs a > 0 and x >= 0");
    if (x == 0.0) return 0.0;
    if (x < a + 1.0) return gamma_p_series(a, x);
    return 1.0 - gamma_q_fraction(a, x);
}

double chi_square_quantile(double p, double dof) {
    if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) internal_error("chi_square_quantile: needs 0 < p < 1 and dof > 0");
    const auto cdf = [dof](double x) { return regularized_gamma_p(0.5 * dof, 0.5 * x); };
    double hi = std::max(1.0, dof);
    while (cdf(hi) < p) hi *= 2.0;
    return bisect_increasing(cdf, p, 0.0, hi);
}

double kolmogorov_survival(double lambda) {
    if (lambda <= 0.0) return 1.0;
    if (lambda < 0.2) return 1.0;  // the series is 1 to double precision here
    double sum = 0.0;
    for (int k = 1; k <= 200; ++k) {
        const double term = std::exp(-2.0 * k * k * lambda * lambda);
        sum += (k % 2 == 1 ? term : -term);
        if (term < 1e-17) break;
    }
    return std::clamp(2.0 * sum, 0.0, 1.0);
}

double normal_quantile(double p) {
    if (!(p > 0.0 && p < 1.0)) internal_error("normal_quantile: needs 0 < p < 1");
    const auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
    return bisect_increasing(cdf, p, -40.0, 40.0);
}

}  // namespace sizetopo::fit
