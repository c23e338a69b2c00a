// Cell-list construction of the Verlet list, and the displacement test that triggers a rebuild.
#include "deposit/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "deposit/system.hpp"

namespace sizetopo::deposit {

namespace {
/// Cells along one periodic axis: at least `cutoff` wide; fewer than 3 cells would visit a
/// neighbour cell twice through the wrap, so then the whole axis is one cell.
bool in_pair_order(const VerletList::Pair& a, const VerletList::Pair& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); }

int periodic_cells(double length, double cutoff) {
    const int n = int(std::floor(length / cutoff));
    return n >= 3 ? n : 1;
}
}  // namespace

void VerletList::build(const PeriodicBox& box, const std::vector<Vec3>& position, const std::vector<double>& radius,
                       double skin) {
    skin_ = skin;
    ++builds_;
    reference_ = position;
    pairs_ = search(box, position, radius, nullptr);
}

void VerletList::rebuild_around(const PeriodicBox& box, const std::vector<Vec3>& position,
                                const std::vector<double>& radius, double keep_within,
                                const std::vector<Vec3>* velocity, double horizon) {
    const std::size_t n = position.size(), old = reference_.size();
    if (old > n) internal_error("VerletList::rebuild_around: fewer particles than at the last build");
    ++builds_;
    // Every pair is decided at the reference positions of its two particles: a kept particle
    // keeps its reference, the others (and new ones) get their current position as reference.
    // A pair left out is then at least r_i + r_j + skin apart at the references, and each
    // particle triggers a rebuild before it is skin/2 from its own: no contact can be missed.
    std::vector<std::uint8_t> searched(n, 1);
    for (std::size_t k = 0; k < old; ++k) {
        const double moved = std::sqrt(box.squared_distance(reference_[k], position[k]));
        searched[k] = moved + (velocity ? (*velocity)[k].norm() * horizon : 0.0) > keep_within;
    }
    reference_.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        if (searched[k]) reference_[k] = position[k];
    auto found = search(box, reference_, radius, &searched);
    // The kept pairs (both ends kept) and the found ones (an end searched) are disjoint and each
    // in (i, j) order: one merge.
    std::vector<Pair> merged;
    merged.reserve(pairs_.size() + found.size());
    std::size_t f = 0;
    for (const auto& pair : pairs_) {
        if (searched[pair.i] || searched[pair.j]) continue;
        while (f < found.size() && in_pair_order(found[f], pair)) merged.push_back(found[f++]);
        merged.push_back(pair);
    }
    merged.insert(merged.end(), found.begin() + std::ptrdiff_t(f), found.end());
    pairs_ = std::move(merged);
}

bool VerletList::add_if_isolated(const PeriodicBox& box, const Vec3& x, const std::vector<double>& radius) {
    const std::size_t k = radius.size() - 1;
    if (radius.empty() || !covers(k)) return false;
    // Every pair (k, j) is then at least r_k + r_j + skin apart at the references, the invariant
    // a build or rebuild_around leaves for every pair outside the list.
    for (std::size_t j = 0; j < k; ++j) {
        const double reach = radius[k] + radius[j] + skin_;
        if (std::abs(reference_[j].z() - x.z()) < reach && box.squared_distance(reference_[j], x) < reach * reach)
            return false;
    }
    reference_.push_back(x);
    return true;
}

std::vector<VerletList::Pair> VerletList::search(const PeriodicBox& box, const std::vector<Vec3>& position,
                                                 const std::vector<double>& radius,
                                                 const std::vector<std::uint8_t>* searched) const {
    const std::size_t n = position.size();
    const double skin = skin_;
    std::vector<Pair> pairs;
    if (n < 2) return pairs;
    double r_max = 0, z_min = position[0].z(), z_max = z_min;
    for (std::size_t i = 0; i < n; ++i) {
        r_max = std::max(r_max, radius[i]);
        z_min = std::min(z_min, position[i].z());
        z_max = std::max(z_max, position[i].z());
    }
    const double cutoff = 2.0 * r_max + skin;
    if (cutoff > 0.5 * std::min(box.lx, box.ly))
        usage_error("footprint too small for the minimum image: 2 r_max + skin = " + std::to_string(cutoff) +
                    " r_p0 exceeds half the footprint edge; use a larger --footprint");
    const int nx = periodic_cells(box.lx, cutoff), ny = periodic_cells(box.ly, cutoff);
    const int nz = std::max(1, int(std::floor((z_max - z_min) / cutoff)) + 1);
    const double cx = box.lx / nx, cy = box.ly / ny;
    auto cell_of = [&](const Vec3& x, int& ix, int& iy, int& iz) {
        ix = std::clamp(int(x.x() / cx), 0, nx - 1);
        iy = std::clamp(int(x.y() / cy), 0, ny - 1);
        iz = std::clamp(int((x.z() - z_min) / cutoff), 0, nz - 1);
    };
    // Counting sort of particles into cells (cell-major, particle index ascending within a cell).
    const std::size_t n_cells = std::size_t(nx) * ny * nz;
    std::vector<std::uint32_t> cell_start(n_cells + 1, 0), cell_particles(n), particle_cell(n);
    for (std::size_t i = 0; i < n; ++i) {
        int ix, iy, iz;
        cell_of(position[i], ix, iy, iz);
        particle_cell[i] = std::uint32_t((std::size_t(iz) * ny + iy) * nx + ix);
        ++cell_start[particle_cell[i] + 1];
    }
    for (std::size_t c = 0; c < n_cells; ++c) cell_start[c + 1] += cell_start[c];
    {
        std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
        for (std::size_t i = 0; i < n; ++i) cell_particles[fill[particle_cell[i]]++] = std::uint32_t(i);
    }
    const int dx_range = nx >= 3 ? 1 : 0, dy_range = ny >= 3 ? 1 : 0;
    // Calls visit(j) for every j within reach of i for which wanted(j) (tested first: cheaper).
    auto near = [&](std::size_t i, auto wanted, auto visit) {
        int ix, iy, iz;
        cell_of(position[i], ix, iy, iz);
        for (int oz = -1; oz <= 1; ++oz) {
            const int jz = iz + oz;
            if (jz < 0 || jz >= nz) continue;
            for (int oy = -dy_range; oy <= dy_range; ++oy) {
                const int jy = (iy + oy + ny) % ny;
                for (int ox = -dx_range; ox <= dx_range; ++ox) {
                    const int jx = (ix + ox + nx) % nx;
                    const std::size_t c = (std::size_t(jz) * ny + jy) * nx + jx;
                    for (std::uint32_t k = cell_start[c]; k < cell_start[c + 1]; ++k) {
                        const std::uint32_t j = cell_particles[k];
                        if (j == i || !wanted(j)) continue;
                        const double reach = radius[i] + radius[j] + skin;
                        if (box.squared_distance(position[i], position[j]) < reach * reach) visit(j);
                    }
                }
            }
        }
    };
    // Each thread takes a contiguous block of i and keeps its pairs; blocks are joined in order
    // (and, around searched particles only, sorted), so the list is the same for any thread count.
    const int n_threads = n > dem::parallel_threshold ? omp_get_max_threads() : 1;
    std::vector<std::vector<Pair>> block_pairs(n_threads);
    if (searched) {
        // Around the searched particles only, each pair once; the threads share them equally (they
        // are mostly the newest, highest indices).
        std::vector<std::uint32_t> around;
        for (std::size_t i = 0; i < n; ++i)
            if ((*searched)[i]) around.push_back(std::uint32_t(i));
        const std::size_t m = around.size();
#pragma omp parallel num_threads(m > 64 ? n_threads : 1)
        {
            const std::size_t t = std::size_t(omp_get_thread_num()), nt = std::size_t(omp_get_num_threads());
            auto& out = block_pairs[t];
            for (std::size_t s = m * t / nt, end = m * (t + 1) / nt; s < end; ++s) {
                const std::uint32_t i = around[s];
                near(i, [&](std::uint32_t j) { return !(*searched)[j] || j > i; },
                     [&](std::uint32_t j) { out.push_back({std::min(i, j), std::max(i, j)}); });
            }
        }
        for (auto& b : block_pairs) pairs.insert(pairs.end(), b.begin(), b.end());
        std::sort(pairs.begin(), pairs.end(), in_pair_order);
        return pairs;
    }
#pragma omp parallel num_threads(n_threads)
    {
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
        const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
        auto& out = block_pairs[t];
        std::vector<std::uint32_t> partners;
        for (std::size_t i = begin; i < end; ++i) {
            partners.clear();
            near(i, [&](std::uint32_t j) { return j > i; }, [&](std::uint32_t j) { partners.push_back(j); });
            std::sort(partners.begin(), partners.end());
            for (auto j : partners) out.push_back({std::uint32_t(i), j});
        }
    }
    std::size_t total = 0;
    for (auto& b : block_pairs) total += b.size();
    pairs.reserve(total);
    for (auto& b : block_pairs) pairs.insert(pairs.end(), b.begin(), b.end());
    return pairs;
}

bool VerletList::needs_rebuild(const PeriodicBox& box, const std::vector<Vec3>& position) const {
    if (!covers(position.size())) return true;
    const std::size_t n = position.size();
    bool moved = false;
#pragma omp parallel for reduction(|| : moved) schedule(static) if (n > dem::parallel_threshold)
    for (std::size_t i = 0; i < n; ++i)
        if (moved_far(box, i, position[i])) moved = true;
    return moved;
}

}  // namespace sizetopo::deposit
