// Regularized incomplete gamma, chi-square, normal and Student's t quantiles (Boost.Math), and the
// Kolmogorov survival function (not in Debian's Boost: written here).
#include "fit/special_functions.hpp"

#include <algorithm>
#include <cmath>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/gamma.hpp>

#include "core/error.hpp"

namespace sizetopo::fit {

double regularized_gamma_p(double a, double x) {
    if (!(a > 0.0) || !(x >= 0.0)) internal_error("regularized_gamma_p: needs a > 0 and x >= 0");
    return boost::math::gamma_p(a, x);
}

double chi_square_quantile(double p, double dof) {
    if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) internal_error("chi_square_quantile: needs 0 < p < 1 and dof > 0");
    return boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), p);
}

double chi_square_survival(double x, double dof) {
    if (!(x >= 0.0) || !(dof > 0.0)) internal_error("chi_square_survival: needs x >= 0 and dof > 0");
    return boost::math::cdf(boost::math::complement(boost::math::chi_squared_distribution<double>(dof), x));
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
    return boost::math::quantile(boost::math::normal_distribution<double>(), p);
}

double students_t_quantile(double p, double dof) {
    if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) internal_error("students_t_quantile: needs 0 < p < 1 and dof > 0");
    return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

}  // namespace sizetopo::fit
