// The small CI deposition shared by the deposit tests.
#pragma once
#include <cstdint>

#include <set>
#include <utility>

#include "deposit/deposition.hpp"
#include "deposit/parameters.hpp"

namespace sizetopo::deposit::fixtures {

/// A small adhesive deposition (Ad = 12 with r_p0 = 2 µm, U0 = 0.5 m/s) made cheap for CI: dense
/// feed, small insertion gap, gravity 1000 m/s² so that the few rebounding spheres return within
/// microseconds (mg/F_C stays 6e-3: adhesion still dominates).
inline Parameters small_adhesive(std::int64_t n, double footprint) {
    Parameters p;
    p.n = n;
    p.footprint = footprint;
    p.ad = 12;
    p.r0 = 2e-6;
    p.resolve_adhesion(true, true, false);
    p.feed_fraction = 0.2;
    p.insertion_gap = 2;
    p.gravity = 1000;
    p.dt = 5e-9;
    p.check_every = 500;
    p.rest_checks = 5;
    p.bulk_margin = 2;
    return p;
}

/// The (i, j) of a deposition's touching contacts (j = UINT32_MAX: the floor).
inline std::set<std::pair<std::uint32_t, std::uint32_t>> contact_pairs(const Deposition& d) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (const auto& c : d.system().report_contacts()) pairs.emplace(c.i, c.j);
    return pairs;
}

}  // namespace sizetopo::deposit::fixtures
