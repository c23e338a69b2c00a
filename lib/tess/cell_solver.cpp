// The cell engine: CGAL Regular_triangulation_3 proposes face pairs, spherical_arcs does the rest
// (docs/tessellation-method.md, sections 2 and 3).
#include "tess/cell_solver.hpp"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <cmath>
#include <limits>
#include <vector>

namespace sizetopo::tess {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct SiteIndex { int value = -1; };
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<SiteIndex, Kernel, CGAL::Regular_triangulation_vertex_base_3<Kernel>>;
using CellBase = CGAL::Regular_triangulation_cell_base_3<Kernel, CGAL::Triangulation_cell_base_3<Kernel>, CGAL::Discard_hidden_points>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Triangulation = CGAL::Regular_triangulation_3<Kernel, Tds>;
using WeightedPoint = Triangulation::Weighted_point;

}  // namespace

struct CellSolver::Impl {
    Triangulation triangulation;
    SiteCache cache;
    CellAccumulator acc;
    std::vector<unsigned char> done;            // done[u * m + v]: pair already processed
    std::vector<std::pair<int, int>> pending;   // pairs redirected by collinear ties
    std::vector<int> link;
    std::size_t m = 0;

    void process(std::span<const Site> sites, int u, int v, std::span<const int> constraints, bool all_sites) {
        if (u > v) std::swap(u, v);
        unsigned char& flag = done[static_cast<std::size_t>(u) * m + static_cast<std::size_t>(v)];
        if (flag) return;
        flag = 1;
        const PairOutcome out = integrate_pair(sites, cache, u, v, constraints, all_sites, acc);
        if (out.redirected) pending.emplace_back(out.redirect_u, out.redirect_v);
    }

    void all_pairs(std::span<const Site> sites) {
        for (int u = 0; u < static_cast<int>(m); ++u)
            for (int v = u + 1; v < static_cast<int>(m); ++v) process(sites, u, v, {}, true);
    }

    bool triangulation_pairs(std::span<const Site> sites) {
        triangulation.clear();
        Triangulation::Vertex_handle hint;
        for (std::size_t k = 0; k < m; ++k) {
            const Site& s = sites[k];
            const WeightedPoint p(Kernel::Point_3(s.a.x(), s.a.y(), s.a.z()), s.a.squaredNorm() + 2.0 * s.b);
            Triangulation::Vertex_handle vh = triangulation.insert(p, hint);
            if (vh != Triangulation::Vertex_handle()) {
                if (vh->info().value < 0) vh->info().value = static_cast<int>(k);
                hint = vh;
            }
        }
        if (triangulation.dimension() < 3) return false;
        for (auto e = triangulation.finite_edges_begin(); e != triangulation.finite_edges_end(); ++e) {
            const auto vu = e->first->vertex(e->second), vv = e->first->vertex(e->third);
            link.clear();
            auto cell = triangulation.incident_cells(*e), first = cell;
            do {
                for (int j = 0; j < 4; ++j) {
                    const auto w = cell->vertex(j);
                    if (w == vu || w == vv || triangulation.is_infinite(w)) continue;
                    const int idx = w->info().value;
                    bool seen = false;
                    for (int x : link) seen |= (x == idx);
                    if (!seen) link.push_back(idx);
                }
            } while (++cell != first);
            process(sites, vu->info().value, vv->info().value, link, false);
        }
        return true;
    }
};

CellSolver::CellSolver() : impl_(std::make_unique<Impl>()) {}
CellSolver::~CellSolver() = default;

void CellSolver::solve(std::span<const Site> sites, Pairs pairs) {
    Impl& s = *impl_;
    s.m = sites.size();
    s.cache.build(sites);
    s.acc.reset(s.m);
    s.done.assign(s.m * s.m, 0);
    s.pending.clear();
    if (pairs == Pairs::all || s.m < 5 || !s.triangulation_pairs(sites)) s.all_pairs(sites);
    // Pairs redirected by collinear ties are checked against every site: they need not be
    // triangulation edges, so they have no link.
    while (!s.pending.empty()) {
        const auto [u, v] = s.pending.back();
        s.pending.pop_back();
        s.process(sites, u, v, {}, true);
    }
    s.acc.finalize();
}

const CellAccumulator& CellSolver::faces() const { return impl_->acc; }

double CellSolver::volume() const {
    double v = 0.0;
    for (double x : impl_->acc.cone_volume) v += x;
    return v;
}

double CellSolver::max_distance() const {
    const CellAccumulator& a = impl_->acc;
    if (a.open || !(a.h_min > 0.0)) return std::numeric_limits<double>::infinity();
    return 1.0 / a.h_min;
}

bool CellSolver::open() const { return impl_->acc.open || !(impl_->acc.h_min > 0.0); }

}  // namespace sizetopo::tess
