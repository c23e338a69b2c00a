// Faces of one cell on the sphere of directions: clipping small-circle arcs and the boundary
// integrals that turn them into exact cell volumes and face areas.
#pragma once
#include <cstddef>
#include <span>
#include <vector>
#include "tess/site.hpp"

namespace sizetopo::tess {

/// Per-site sums over the arcs processed so far for one cell.
struct CellAccumulator {
    std::vector<double> cone_volume;  ///< (1/3) ∫_{F_k} h_k^-3 dΩ: the part of the cell volume seen through face k
    std::vector<double> area;         ///< area of face k
    std::vector<double> solid_angle;  ///< ∫_{F_k} dΩ: the solid angle face k subtends at the centre
    std::vector<unsigned char> has_arc;  ///< face k has at least one arc of positive length
    double h_min = 0.0;               ///< smallest h on any arc: the farthest cell point is at 1 / h_min
    bool open = false;                ///< an arc of the infinity site was found: the cell is not closed
    /// Integrals of one pair's arcs, kept apart until finalize() so that the sums do not depend
    /// on the order in which pairs were found (the triangulation's memory layout varies with
    /// what the thread solved before; results must not depend on the thread count).
    struct PairSums { int u, v; double volume_u, volume_v, area_u, area_v, solid_u, solid_v; };
    std::vector<PairSums> pairs;
    void reset(std::size_t n_sites);
    /// Adds the pair sums in (u, v) order into cone_volume, area and solid_angle.
    void finalize();
};

/// Outcome of one pair: either handled (arcs integrated, possibly none), or the pair's circle
/// is shared with a third site collinear with them in (a, b) space and one of the pair is the
/// middle one, whose face is degenerate (docs/tessellation-method.md, section 2). Then the pair
/// (redirect_u, redirect_v) of the outer sites carries the arc and must be processed instead.
struct PairOutcome {
    bool redirected = false;
    int redirect_u = -1, redirect_v = -1;
};

/// Precomputed per-site quantities used by every arc.
struct SiteCache {
    std::vector<double> norm_a;  ///< |a_k|
    void build(std::span<const Site> sites);
};

/// The arc of the circle h_u = h_v on the unit sphere where h_u >= h_k for every constraint k
/// (every site when all_sites is true). Integrates the Stokes boundary
/// forms of the volume, the area and the solid angle of faces u and v along it (adaptive Gauss-Kronrod 7/15) and
/// adds them to `acc`. Never uses constructed vertices, only the sites' (a, b), so lattice
/// degeneracies cannot produce inconsistent polygons.
PairOutcome integrate_pair(std::span<const Site> sites, const SiteCache& cache, int u, int v,
                           std::span<const int> constraints, bool all_sites, CellAccumulator& acc);

/// The face-area density of one site, h^-3 sqrt(h^2 + |a|^2 - (a·w)^2), integrated from the
/// site's pole: mean(h) is the mean over [u, 1] of g(u) = sqrt(2 alpha b u + alpha^2 + b^2) /
/// (alpha u + b)^3 for h = alpha u + b (docs/tessellation-method.md, section 3). The constants
/// of the closed form are computed once per site and arc.
struct AreaDensity {
    AreaDensity(double alpha, double b);
    double mean(double h) const;
    double alpha, b, h0, c, sc, sp0, inv_2c, pole_term;  // pole_term = P(h0)^{3/2} / h0^2
    enum class Kind { closed_form, paraboloid, panels } kind;
};

/// Mean over [u, 1] of the face-area density g(u) = sqrt(2 a b u + a^2 + b^2) / (a u + b)^3 of a
/// site with |a| = alpha, offset b (exposed for tests). h = alpha u + b.
double mean_area_density(double alpha, double b, double h);

/// Gauss-Kronrod 7/15 nodes (positive half, last = 0) and weights (exposed for tests).
struct GaussKronrod15 {
    static const double nodes[8];
    static const double kronrod_weights[8];
    static const double gauss_weights[4];  ///< for nodes[1], nodes[3], nodes[5], nodes[7]
};

}  // namespace sizetopo::tess
