// One cell from its sites: candidate face pairs (CGAL regular triangulation or all pairs),
// exact arcs and integrals. CGAL stays inside cell_solver.cpp.
#pragma once
#include <memory>
#include <span>
#include "tess/spherical_arcs.hpp"

namespace sizetopo::tess {

/// Solves cells one after the other, reusing its buffers; one per thread.
class CellSolver {
public:
    /// How face pairs are proposed: by the edges of the regular triangulation of the weighted
    /// points (a_k, |a_k|^2 + 2 b_k) (fast), or by testing every pair against every site (slow,
    /// an independent check of the first).
    enum class Pairs { triangulation, all };
    CellSolver();
    ~CellSolver();
    CellSolver(const CellSolver&) = delete;
    CellSolver& operator=(const CellSolver&) = delete;

    /// Computes the cell bounded by `sites` (in the cell's own frame: centre at the origin).
    void solve(std::span<const Site> sites, Pairs pairs = Pairs::triangulation);
    /// Per-site face integrals of the last solve().
    const CellAccumulator& faces() const;
    /// Volume of the last cell (sum of cone volumes); meaningless when open().
    double volume() const;
    /// Distance from the centre to the farthest point of the cell (infinite when open()).
    double max_distance() const;
    /// True when the sites do not close the cell (the infinity site owns a face).
    bool open() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sizetopo::tess
