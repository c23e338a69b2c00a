// The plain reference loop of the granocentric model: steps (i)-(vii) of the paper taken
// literally (arrays of m potential neighbours, Eq. 4 as printed, Eq. 5's arccos, Eq. 7 as
// printed), to check the fast path in Granocentric::cell().
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>
#include "core/error.hpp"
#include "model/geometry.hpp"
#include "model/granocentric.hpp"

namespace sizetopo::model {

Cell reference_cell(const ModelParams& p, const GapLaw& gap, Rng& rng, SizeSampler& size) {
    constexpr double pi = std::numbers::pi;
    if (p.neighbour_bias != 0.0) usage_error("reference_cell: --neighbour-bias is a variant of the fast path only (the reference is the paper's loop)");
    Cell c;
    c.r_c = size(rng);                                                    // (i) the centre
    const std::size_t chunk = p.max_neighbours > 0 ? std::size_t(p.max_neighbours) : 64;
    std::vector<double> r_p, d_s, omega;
    std::vector<bool> contact;

    // (i)-(iv) for `count` more potential neighbours, each step over the whole new slice.
    auto draw_potential_neighbours = [&](std::size_t count) {
        const std::size_t first = r_p.size();
        for (std::size_t i = 0; i < count; ++i) r_p.push_back(size(rng));                  // (i)
        for (std::size_t i = 0; i < count; ++i) contact.push_back(rng.uniform() <= p.p_c);         // (ii)
        for (std::size_t i = first; i < r_p.size() && i < std::size_t(p.z_min); ++i) contact[i] = true;
        for (std::size_t i = first; i < r_p.size(); ++i) {                                          // (iii)
            double gap_i = contact[i] ? 0.0 : gap.sample_reference(rng);
            if (p.gap_scaling == GapScaling::pair) gap_i *= 0.5 * (c.r_c + r_p[i]);
            d_s.push_back(gap_i);
        }
        for (std::size_t i = first; i < r_p.size(); ++i) {                                          // (iv) Eq. 4
            const double D = c.r_c + r_p[i] + d_s[i];
            omega.push_back(2 * pi * (1 - std::sqrt(D * D - r_p[i] * r_p[i]) / D));
        }
    };

    // (v) n_b: the cumulative sum of the first n_b is below Omega*, that of n_b + 1 is not.
    draw_potential_neighbours(chunk);
    std::size_t k = 0;
    double cumulative = 0;
    for (;;) {
        while (k < omega.size() && cumulative + omega[k] < p.omega_star) cumulative += omega[k++];
        if (k < omega.size() || p.max_neighbours > 0) break;
        draw_potential_neighbours(chunk);
    }
    c.saturated = k == omega.size();
    std::size_t n_b = k;
    if (!c.saturated) {
        const bool include = p.include_next == IncludeNext::always ||
                             (p.include_next == IncludeNext::random && rng.uniform() < 0.5);
        if (include) ++n_b;
    }
    c.n_b = int(n_b);
    for (std::size_t i = 0; i < n_b; ++i) c.z += contact[i];

    // (vi) Omega_tot and the redistributed solid angles.
    double omega_tot = 0;
    for (std::size_t i = 0; i < n_b; ++i) omega_tot += omega[i];
    c.omega_tot = omega_tot;

    // The occlusion variant: walk the neighbours nearest first (stable in d_s), each keeping the
    // part of its cap the sphere's still-uncovered fraction leaves it, then scale to 4 pi.
    std::vector<double> visible(omega.begin(), omega.begin() + std::ptrdiff_t(n_b));
    double visible_tot = omega_tot;
    if (p.redistribution == Redistribution::occlusion) {
        std::vector<std::size_t> order(n_b);
        for (std::size_t i = 0; i < n_b; ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d_s[a] < d_s[b]; });
        double uncovered = 1.0;
        visible_tot = 0;
        for (std::size_t i : order) {
            visible[i] = omega[i] * uncovered;
            uncovered *= 1 - omega[i] / (4 * pi);
            visible_tot += visible[i];
        }
    }

    // (vii) Eq. 5 then Eq. 7 per neighbour; a cone past the asymptote makes the cell invalid.
    c.valid = n_b >= 1;
    double v_c = 0;
    for (std::size_t i = 0; i < n_b; ++i) {
        double delta = 0;
        if (p.redistribution == Redistribution::proportional) delta = (4 * pi - omega_tot) * omega[i] / omega_tot;
        if (p.redistribution == Redistribution::equal) delta = (4 * pi - omega_tot) / double(n_b);
        if (p.redistribution == Redistribution::occlusion) delta = 4 * pi * visible[i] / visible_tot - omega[i];
        const double real_angle = omega[i] + delta;
        const double theta_c = std::acos(std::max(-1.0, 1 - real_angle / (2 * pi)));
        const double D = c.r_c + r_p[i] + d_s[i];
        if (!(real_angle > 0) || !(r_p[i] - c.r_c + D * std::cos(theta_c) > 0)) c.valid = false;
        else v_c += capped_cone_volume_eq7(c.r_c, r_p[i], d_s[i], theta_c);
    }
    c.v_c = c.valid ? v_c : INFINITY;
    c.phi_local = c.valid ? 4.0 / 3.0 * pi * std::pow(c.r_c, 3) / v_c : 0.0;
    return c;
}

}  // namespace sizetopo::model
