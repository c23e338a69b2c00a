// Chan's pairwise merge of two streamed least-squares lines (linear_fit.hpp).
#include "core/linear_fit.hpp"

namespace sizetopo {

void LinearFit::merge(const LinearFit& o) {
    if (o.n == 0) return;
    if (n == 0) { *this = o; return; }
    const double total = n + o.n, dx = o.mean_x() - mean_x(), dy = o.mean_y() - mean_y();
    const double cxx_total = cxx() + o.cxx() + dx * dx * n * o.n / total;
    const double cxy_total = cxy() + o.cxy() + dx * dy * n * o.n / total;
    shift_x = mean_x() + dx * o.n / total;
    shift_y = mean_y() + dy * o.n / total;
    sx = sy = 0;
    sxx = cxx_total;
    sxy = cxy_total;
    n = total;
}

}  // namespace sizetopo
