// The radical (Laguerre, power) tessellation: plane faces of equal power distance |x-c|^2 - r^2.
#include "tess/backend.hpp"

namespace sizetopo::tess {
namespace {

// The radical plane of i and j: 2 t w·D = |D|^2 + r_i^2 - r_j^2 along c_i + t w, so
// 1/t_j = a·w with a = 2 D / (|D|^2 + r_i^2 - r_j^2), b = 0 (Aurenhammer 1987, power diagrams).
// c_i lies in its own cell only while |D|^2 + r_i^2 - r_j^2 > 0.
bool radical_site(const Vec3& d, double r_i, double r_j, Site& out) {
    const double offset = d.squaredNorm() + (r_i - r_j) * (r_i + r_j);
    if (!(offset > 0.0)) return false;
    out.a = (2.0 / offset) * d;
    out.b = 0.0;
    return true;
}

// closest_distance = (|D|^2 + r_i^2 - r_j^2) / (2|D|), increasing in |D| for |D| >= 0 and
// decreasing in r_j.
double radical_bound(double distance, double r_i, double r_max) {
    return (distance * distance + (r_i - r_max) * (r_i + r_max)) / (2.0 * distance);
}

}  // namespace

extern const Backend radical_backend{
    "radical", "radical (Laguerre) tessellation: plane faces of equal power distance; not the navigation map",
    radical_site, radical_bound, false};

}  // namespace sizetopo::tess
