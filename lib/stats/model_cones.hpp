// The granocentric model's steps (vi)-(vii) (Liu et al., arXiv:1805.12391, Eqs. 5 and 7) applied
// to a DEM cell's own counted neighbours, with their actual r_p and d_s: the common body of the
// phi_cone* statistics, which differ only in the model's redistribution and in the solid angle
// each neighbour's cone starts from.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>
#include "model/granocentric.hpp"
#include "stats/stat.hpp"

namespace sizetopo::stats {

/// phi_local of `model`.close_cell over every bounded cell's counted neighbours, neighbour entry k
/// starting from solid angle omega_of(k); NaN for unbounded cells and where a cone passes the
/// sheet's asymptote.
std::vector<double> model_cones(const StatsContext& ctx, const model::Granocentric& model,
                                const std::function<double(std::int64_t)>& omega_of);

}  // namespace sizetopo::stats
