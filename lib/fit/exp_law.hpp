// Weighted nonlinear least-squares fits of the paper's "simple exponential laws" of the model
// parameters in Ad (Fig. 5b for <Omega_tot>, Fig. 5d for p_c): y = a + b exp(c x), x = Ad or log10 Ad.
#pragma once
#include <memory>
#include <string>
#include <vector>
#include <Eigen/Core>

namespace sizetopo::fit {

/// How the abscissa is built from Ad. One subclass per form (exp_law_forms.cpp), one registry row.
class LawForm {
public:
    virtual ~LawForm() = default;
    virtual std::string name() const = 0;         ///< e.g. "exp_ad", "exp_log10_ad"
    virtual std::string formula() const = 0;      ///< for laws.csv, e.g. "a + b*exp(c*Ad)"
    virtual double abscissa(double ad) const = 0; ///< x(Ad); Ad > 0
};
const std::vector<std::unique_ptr<LawForm>>& law_forms();

/// One fitted law y = a + b exp(c x).
struct LawFit {
    std::string form;
    Eigen::Vector3d coefficients = Eigen::Vector3d::Zero();   ///< (a, b, c)
    Eigen::Vector3d uncertainties = Eigen::Vector3d::Zero();  ///< one standard error each
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    std::vector<double> residuals;  ///< y_i - f(x_i), in input order
    double chi_square = 0;          ///< sum ((y_i - f(x_i)) / s_i)^2
    int dof = 0;                    ///< points - 3; 0: an exact interpolation, uncertainties NaN
    bool scaled_by_chi_square = false;  ///< covariance multiplied by chi^2/dof (relative weights)
    double rms_residual() const;
    double evaluate(double x) const;
};

/// Options of fit_exponential_law.
struct LawFitOptions {
    /// false: the s_i are relative weights and the covariance is scaled by chi^2/dof (as
    /// scipy's curve_fit with absolute_sigma=False); true: the s_i are absolute standard errors.
    bool absolute_sigma = false;
};

/// Fits y = a + b exp(c x) to points (x_i, y_i) with standard errors s_i (> 0) by weighted
/// Levenberg-Marquardt (Eigen unsupported, MINPACK lmder) started from the best grid point in c
/// (a and b are then linear). Covariance = (J^T W J)^-1 at the minimum. Needs >= 3 points with
/// >= 3 distinct x; throws a data error naming `what` otherwise. With exactly 3 points (dof 0) the
/// law passes through them: the covariance and uncertainties are NaN (nothing measures them).
LawFit fit_exponential_law(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<double>& sigma, const LawFitOptions& options,
                           const std::string& what);

}  // namespace sizetopo::fit
