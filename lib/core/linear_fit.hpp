// A streamed, mergeable least-squares line: the model's n_b(r) (granocentric-mc's nb_slope) and
// fitparams' n_b(r) of the DEM cells (the neighbours' size bias) are fitted by the same code.
#pragma once
#include <algorithm>

namespace sizetopo {

/// Ordinary least squares of y on x, streamed (like model::Moments): sums of x - shift_x, y - shift_y and
/// their products (shifts = the first point; no division per point), Chan-merged.
struct LinearFit {
    double n = 0, shift_x = 0, shift_y = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    void add(double x, double y) {
        if (n == 0) { shift_x = x; shift_y = y; }
        const double dx = x - shift_x, dy = y - shift_y;
        n += 1;
        sx += dx;
        sy += dy;
        sxx += dx * dx;
        sxy += dx * dy;
    }
    void merge(const LinearFit& o);
    double mean_x() const { return n > 0 ? shift_x + sx / n : 0.0; }
    double mean_y() const { return n > 0 ? shift_y + sy / n : 0.0; }
    /// Sums of squared deviations of x, and of products of deviations.
    double cxx() const { return n > 0 ? std::max(0.0, sxx - sx * sx / n) : 0.0; }
    double cxy() const { return n > 0 ? sxy - sx * sy / n : 0.0; }
    double slope() const { return cxx() > 0 ? cxy() / cxx() : 0.0; }
    double intercept() const { return mean_y() - slope() * mean_x(); }
};

}  // namespace sizetopo
