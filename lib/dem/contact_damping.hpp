// Damping slot: the normal (and, through η_T = η_N, tangential) dissipation coefficient.
#pragma once
#include <cmath>

#include "dem/contact_model.hpp"

namespace sizetopo::dem {

/// η_N = α√(m* k_N), k_N = (4/3)E*a (seed Eq. 1; Marshall 2009; LAMMPS `damping tsuji` with
/// α = its polynomial of e; reference §1.5). Built from the elastic stiffness, never from the
/// cohesive force (LAMMPS issue #4180).
struct DampingMarshall {
    static constexpr const char* keyword = "marshall";
    static double coefficient(const ModelCoefficients& c, const PairCoefficients& p, const NormalState& s) {
        return c.damping_alpha * std::sqrt(p.effective_mass * s.stiffness);
    }
};

/// No dissipation.
struct DampingNone {
    static constexpr const char* keyword = "none";
    static double coefficient(const ModelCoefficients&, const PairCoefficients&, const NormalState&) { return 0.0; }
};

}  // namespace sizetopo::dem
