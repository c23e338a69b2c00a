// Exact KS and W1 distances between piecewise-linear CDFs.
#include "compare/distance.hpp"
#include <algorithm>
#include <cmath>
#include <numeric>
#include "core/error.hpp"

namespace sizetopo::compare {

PiecewiseCdf PiecewiseCdf::from_samples(std::vector<double> x) {
    x.erase(std::remove_if(x.begin(), x.end(), [](double v) { return std::isnan(v); }), x.end());
    return from_weighted(x, std::vector<double>(x.size(), 1.0));
}

PiecewiseCdf PiecewiseCdf::from_weighted(const std::vector<double>& values, const std::vector<double>& weights) {
    if (values.size() != weights.size()) internal_error("from_weighted: values and weights differ in length");
    std::vector<size_t> order(values.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
    PiecewiseCdf c;
    if (total <= 0) return c;
    double acc = 0;
    for (size_t k = 0; k < order.size(); ++k) {
        const double v = values[order[k]];
        if (!c.x_.empty() && c.x_.back() == v) { acc += weights[order[k]]; c.fr_.back() = acc / total; continue; }
        c.x_.push_back(v);
        c.fl_.push_back(acc / total);
        acc += weights[order[k]];
        c.fr_.push_back(acc / total);
    }
    // A step function: flat between knots, i.e. fl_[i+1] == fr_[i] already.
    c.fr_.back() = 1.0;
    return c;
}

PiecewiseCdf PiecewiseCdf::from_histogram(const std::vector<double>& edges, const std::vector<double>& counts) {
    if (edges.size() != counts.size() + 1) internal_error("from_histogram: need K+1 edges for K counts");
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    PiecewiseCdf c;
    if (total <= 0) return c;
    double acc = 0;
    for (size_t i = 0; i < edges.size(); ++i) {
        c.x_.push_back(edges[i]);
        c.fl_.push_back(acc / total);
        c.fr_.push_back(acc / total);
        if (i < counts.size()) acc += counts[i];
    }
    c.fl_.back() = c.fr_.back() = 1.0;
    return c;
}

double PiecewiseCdf::operator()(double x) const {
    if (x_.empty() || x < x_.front()) return 0.0;
    if (x >= x_.back()) return 1.0;
    const size_t i = size_t(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;  // x_[i] <= x < x_[i+1]
    if (x == x_[i]) return fr_[i];
    const double t = (x - x_[i]) / (x_[i + 1] - x_[i]);
    return fr_[i] + t * (fl_[i + 1] - fr_[i]);
}

double PiecewiseCdf::left(double x) const {
    if (x_.empty() || x <= x_.front()) return x_.empty() || x < x_.front() ? 0.0 : fl_.front();
    if (x > x_.back()) return 1.0;
    const size_t i = size_t(std::lower_bound(x_.begin(), x_.end(), x) - x_.begin());  // x_[i-1] < x <= x_[i]
    if (i < x_.size() && x == x_[i]) return fl_[i];
    return (*this)(x);
}

double PiecewiseCdf::mean() const {
    // E[X] = ∫ x dF: jumps contribute x (fr - fl); linear pieces contribute their midpoint times mass.
    double m = 0;
    for (size_t i = 0; i < x_.size(); ++i) {
        m += x_[i] * (fr_[i] - fl_[i]);
        if (i + 1 < x_.size()) m += 0.5 * (x_[i] + x_[i + 1]) * (fl_[i + 1] - fr_[i]);
    }
    return m;
}

namespace {
std::vector<double> merged_knots(const PiecewiseCdf& a, const PiecewiseCdf& b) {
    std::vector<double> k = a.knots();
    k.insert(k.end(), b.knots().begin(), b.knots().end());
    std::sort(k.begin(), k.end());
    k.erase(std::unique(k.begin(), k.end()), k.end());
    return k;
}
}  // namespace

double ks_distance(const PiecewiseCdf& a, const PiecewiseCdf& b) {
    if (a.empty() || b.empty()) return NAN;
    double d = 0;
    // Between merged knots both CDFs are linear, so |F1 - F2| peaks at a knot (from one side).
    for (double x : merged_knots(a, b)) d = std::max({d, std::fabs(a(x) - b(x)), std::fabs(a.left(x) - b.left(x))});
    return d;
}

double wasserstein1(const PiecewiseCdf& a, const PiecewiseCdf& b) {
    if (a.empty() || b.empty()) return NAN;
    const auto k = merged_knots(a, b);
    double w = 0;
    for (size_t i = 0; i + 1 < k.size(); ++i) {
        const double h = k[i + 1] - k[i];
        const double d0 = a(k[i]) - b(k[i]);                   // just right of the left knot
        const double d1 = a.left(k[i + 1]) - b.left(k[i + 1]);  // just left of the right knot
        // ∫ over [0, h] of |d0 + (d1 - d0) t/h|: exact, with the sign change split out.
        if (d0 * d1 >= 0) w += 0.5 * h * (std::fabs(d0) + std::fabs(d1));
        else w += 0.5 * h * (d0 * d0 + d1 * d1) / (std::fabs(d0) + std::fabs(d1));
    }
    return w;
}

ProfileError profile_error(const std::vector<double>& dem_mean, const std::vector<double>& dem_sem,
                           const std::vector<double>& model_mean) {
    ProfileError e;
    double s = 0;
    const size_t n = std::min({dem_mean.size(), dem_sem.size(), model_mean.size()});
    for (size_t i = 0; i < n; ++i) {
        if (!std::isfinite(dem_mean[i]) || !std::isfinite(model_mean[i]) || !(dem_sem[i] > 0)) continue;
        const double z = (model_mean[i] - dem_mean[i]) / dem_sem[i];
        s += z * z;
        ++e.bins;
    }
    e.rms_z = e.bins ? std::sqrt(s / e.bins) : NAN;
    return e;
}

}  // namespace sizetopo::compare
