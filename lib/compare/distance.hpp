// Distances between two distributions, each given as samples or as a histogram: the
// Kolmogorov-Smirnov distance sup|F1 - F2| and the Wasserstein-1 distance ∫|F1 - F2| dx,
// computed exactly on piecewise-linear CDFs (no resampling, no binning of samples).
#pragma once
#include <vector>

namespace sizetopo::compare {

/// A CDF that is linear between knots and may jump at a knot: F(x) = 0 before the first knot,
/// 1 after the last. Samples give a step function (flat between jumps); a histogram of a
/// continuous variable gives a piecewise-linear one; a histogram of an integer variable (unit
/// bins centred on integers) is better entered as samples or with `discrete` (jumps at centres).
class PiecewiseCdf {
public:
    /// Empirical CDF of samples (NaNs are an error for the caller to avoid; they are ignored).
    static PiecewiseCdf from_samples(std::vector<double> x);
    /// Weighted samples (e.g. an integer-valued PMF: values and probabilities).
    static PiecewiseCdf from_weighted(const std::vector<double>& values, const std::vector<double>& weights);
    /// Histogram with `edges` (K+1, increasing) and `counts` (K, any non-negative scale): mass
    /// spread uniformly inside each bin.
    static PiecewiseCdf from_histogram(const std::vector<double>& edges, const std::vector<double>& counts);
    /// F(x) just after x (right-continuous).
    double operator()(double x) const;
    /// F just before x.
    double left(double x) const;
    bool empty() const { return x_.empty(); }
    const std::vector<double>& knots() const { return x_; }
    /// The mean of the distribution.
    double mean() const;
private:
    // Knots x_ with F just before (fl_) and just after (fr_) each; linear from fr_[i] at x_[i] to fl_[i+1] at x_[i+1].
    std::vector<double> x_, fl_, fr_;
};

/// sup_x |F1(x) - F2(x)|, exact (checked at every knot from both sides).
double ks_distance(const PiecewiseCdf& a, const PiecewiseCdf& b);
/// ∫ |F1(x) - F2(x)| dx, exact for piecewise-linear CDFs.
double wasserstein1(const PiecewiseCdf& a, const PiecewiseCdf& b);

/// χ²-like profile error: sqrt(mean over bins of ((model - dem) / dem_sem)²), over bins where
/// both are finite and dem_sem > 0; also reports the number of bins used.
struct ProfileError {
    double rms_z = 0.0;  ///< root-mean-square of the standardised differences
    int bins = 0;
};
ProfileError profile_error(const std::vector<double>& dem_mean, const std::vector<double>& dem_sem,
                           const std::vector<double>& model_mean);

}  // namespace sizetopo::compare
