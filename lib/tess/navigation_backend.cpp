// The navigation map (additively weighted / set Voronoi): faces equidistant from two surfaces.
#include <cmath>
#include "tess/backend.hpp"

namespace sizetopo::tess {
namespace {

// docs/tessellation-method.md, section 1: along c_i + t w the face towards j (D = c_j - c_i,
// delta = r_j - r_i) is at t_j = (|D|^2 - delta^2) / (2 (w·D + delta)), so
// 1/t_j = a·w + b with a = D / A, b = delta / A, A = (|D|^2 - delta^2) / 2. Valid while A > 0,
// i.e. while neither sphere contains the other (slight overlaps are allowed).
bool navigation_site(const Vec3& d, double r_i, double r_j, Site& out) {
    const double delta = r_j - r_i;
    const double dist = d.norm();
    if (!(dist > std::abs(delta))) return false;
    const double half_a = 0.5 * (dist - delta) * (dist + delta);
    out.a = d / half_a;
    out.b = delta / half_a;
    return true;
}

// closest_distance = (|D| - delta) / 2 >= (|D| + r_i - r_max) / 2.
double navigation_bound(double distance, double r_i, double r_max) { return 0.5 * (distance + r_i - r_max); }

}  // namespace

extern const Backend navigation_backend{
    "navigation", "navigation map (Richard et al. 2001): faces equidistant from both sphere surfaces",
    navigation_site, navigation_bound, true};

}  // namespace sizetopo::tess
