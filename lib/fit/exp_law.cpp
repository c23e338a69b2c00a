// Weighted Levenberg-Marquardt fit of y = a + b exp(c x), with a linear grid search in c for the start.
#include "fit/exp_law.hpp"
#include <algorithm>
#include <cmath>
#include <set>
#include <unsupported/Eigen/NonLinearOptimization>
#include <Eigen/Dense>
#include "core/error.hpp"

namespace sizetopo::fit {
namespace {

// Residual functor in the form Eigen's LevenbergMarquardt expects: r_i = (f(x_i) - y_i) / s_i.
struct WeightedExpResiduals {
    using Scalar = double;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;

    const std::vector<double>& x;
    const std::vector<double>& y;
    const std::vector<double>& s;

    int inputs() const { return 3; }
    int values() const { return int(x.size()); }
    int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
        for (std::size_t i = 0; i < x.size(); ++i) r[i] = (p[0] + p[1] * std::exp(p[2] * x[i]) - y[i]) / s[i];
        return 0;
    }
    int df(const Eigen::VectorXd& p, Eigen::MatrixXd& jac) const {
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double e = std::exp(p[2] * x[i]);
            jac(i, 0) = 1.0 / s[i];
            jac(i, 1) = e / s[i];
            jac(i, 2) = p[1] * x[i] * e / s[i];
        }
        return 0;
    }
};

// For fixed c the model is linear in (a, b): weighted linear least squares. Returns chi^2.
double linear_in_ab(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& s,
                    double c, double& a, double& b) {
    Eigen::MatrixXd design(x.size(), 2);
    Eigen::VectorXd rhs(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        design(i, 0) = 1.0 / s[i];
        design(i, 1) = std::exp(c * x[i]) / s[i];
        rhs[i] = y[i] / s[i];
    }
    const Eigen::Vector2d ab = design.colPivHouseholderQr().solve(rhs);
    a = ab[0];
    b = ab[1];
    return (design * ab - rhs).squaredNorm();
}

}  // namespace

double LawFit::evaluate(double x) const { return coefficients[0] + coefficients[1] * std::exp(coefficients[2] * x); }

double LawFit::rms_residual() const {
    if (residuals.empty()) return 0;
    double s = 0;
    for (double r : residuals) s += r * r;
    return std::sqrt(s / residuals.size());
}

LawFit fit_exponential_law(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& sigma, const LawFitOptions& options,
                           const std::string& what) {
    if (x.size() != y.size() || x.size() != sigma.size()) internal_error("fit_exponential_law: length mismatch");
    std::set<double> distinct(x.begin(), x.end());
    if (x.size() < 3 || distinct.size() < 3)
        data_error(what, "an exponential law a + b exp(c x) needs at least 3 distinct Ad values, found " +
                             std::to_string(distinct.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) data_error(what, "non-finite point in the law fit");
        if (!(sigma[i] > 0) || !std::isfinite(sigma[i]))
            data_error(what, "standard error of point " + std::to_string(i) + " is not positive (" +
                                 std::to_string(sigma[i]) + "); use unweighted fitting");
    }

    // Start: scan c over +-[1e-3, 1e3] / (x range), log-spaced, keeping the best linear (a, b).
    const double range = *distinct.rbegin() - *distinct.begin();
    Eigen::VectorXd p(3);
    double best = std::numeric_limits<double>::infinity();
    for (int sign : {-1, 1})
        for (int k = 0; k <= 120; ++k) {
            const double c = sign * std::pow(10.0, -3.0 + 6.0 * k / 120.0) / range;
            double a, b;
            const double chi2 = linear_in_ab(x, y, sigma, c, a, b);
            if (chi2 < best) { best = chi2; p << a, b, c; }
        }

    WeightedExpResiduals residuals{x, y, sigma};
    Eigen::LevenbergMarquardt<WeightedExpResiduals> lm(residuals);
    lm.parameters.xtol = 1e-14;
    lm.parameters.ftol = 1e-14;
    lm.parameters.maxfev = 4000;
    const auto status = lm.minimize(p);
    if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters)
        internal_error("fit_exponential_law: improper LM parameters");
    if (!p.allFinite()) data_error(what, "the exponential law fit diverged");

    LawFit fit;
    fit.coefficients = p;
    Eigen::VectorXd r(x.size());
    residuals(p, r);
    fit.chi_square = r.squaredNorm();
    fit.dof = int(x.size()) - 3;
    for (std::size_t i = 0; i < x.size(); ++i) fit.residuals.push_back(y[i] - fit.evaluate(x[i]));

    Eigen::MatrixXd jac(x.size(), 3);
    residuals.df(p, jac);
    const Eigen::Matrix3d normal = jac.transpose() * jac;
    Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
    if (!lu.isInvertible())
        data_error(what, "the exponential law is degenerate at the fit (b = 0 or flat data): coefficients undetermined");
    fit.covariance = lu.inverse();
    if (!options.absolute_sigma && fit.dof > 0) {
        fit.covariance *= fit.chi_square / fit.dof;
        fit.scaled_by_chi_square = true;
    }
    fit.uncertainties = fit.covariance.diagonal().cwiseSqrt();
    if (fit.dof == 0) {
        // Three coefficients through three points: the residuals vanish whatever the errors of the
        // points, so (J^T W J)^-1 only propagates the assumed sigmas; no spread is measured.
        fit.covariance.setConstant(std::numeric_limits<double>::quiet_NaN());
        fit.uncertainties.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    return fit;
}

}  // namespace sizetopo::fit
