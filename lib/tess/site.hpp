// Direction-space sites: every face of a cell, seen from its sphere's centre, as an affine h(w).
#pragma once
#include <cstdint>
#include "core/vec.hpp"

namespace sizetopo::tess {

/// A boundary candidate of one cell, seen from the centre c_i of its sphere. Along the ray
/// c_i + t w (|w| = 1) the candidate's face is met at t = 1 / h(w), with h(w) = a·w + b affine in w
/// (docs/tessellation-method.md, section 1). h(w) <= 0 means the face is never met.
/// The cell boundary is R(w) = 1 / max_k h_k(w); argmax_k h_k is the power diagram of the
/// weighted points (a_k, |a_k|^2 + 2 b_k) restricted to the unit sphere.
struct Site {
    Vec3 a = Vec3::Zero();
    double b = 0.0;
    /// Smallest distance from c_i to the face, 1 / max_w h(w) = 1 / (|a| + b).
    double closest_distance() const { return 1.0 / (a.norm() + b); }
};

/// What a site stands for in the output.
enum class SiteKind : std::int8_t { infinity, floor, top, side_wall, sphere };

}  // namespace sizetopo::tess
