// The modified granocentric model: parameters, the fast per-cell path and steps (vi)-(vii).
#include "model/granocentric.hpp"
#include <cmath>
#include <sstream>
#include "core/error.hpp"
#include "model/geometry.hpp"

namespace sizetopo::model {

namespace {
constexpr double pi = std::numbers::pi;
template <class E>
E parse_choice(const std::string& s, const char* option, std::initializer_list<std::pair<const char*, E>> choices) {
    std::string known;
    for (const auto& [name, value] : choices) {
        if (s == name) return value;
        known += std::string(known.empty() ? "" : ", ") + name;
    }
    usage_error(std::string(option) + ": unknown value '" + s + "' (expected " + known + ")");
}
}  // namespace

IncludeNext parse_include_next(const std::string& s) {
    return parse_choice<IncludeNext>(s, "--include-next", {{"random", IncludeNext::random}, {"never", IncludeNext::never}, {"always", IncludeNext::always}});
}
Redistribution parse_redistribution(const std::string& s) {
    return parse_choice<Redistribution>(s, "--redistribute", {{"proportional", Redistribution::proportional}, {"equal", Redistribution::equal}, {"none", Redistribution::none}});
}
GapScaling parse_gap_scaling(const std::string& s) {
    return parse_choice<GapScaling>(s, "--gap-scaling", {{"absolute", GapScaling::absolute}, {"pair", GapScaling::pair}});
}
std::string to_string(IncludeNext v) { return v == IncludeNext::random ? "random" : v == IncludeNext::never ? "never" : "always"; }
std::string to_string(Redistribution v) { return v == Redistribution::proportional ? "proportional" : v == Redistribution::equal ? "equal" : "none"; }
std::string to_string(GapScaling v) { return v == GapScaling::absolute ? "absolute" : "pair"; }

void ModelParams::validate() const {
    sizes.validate();
    if (!(p_c >= 0.0 && p_c <= 1.0))
        usage_error("--pc: the contact probability must lie in [0, 1], got " + std::to_string(p_c));
    if (!(omega_star > 0.0 && omega_star <= 4.0 * pi * (1 + 1e-12)))
        usage_error("--omega-star: Omega*_tot must lie in (0, 4] in units of pi, got " + std::to_string(omega_star / pi));
    if (z_min < 0) usage_error("--zmin: must be >= 0, got " + std::to_string(z_min));
    if (max_neighbours < 0) usage_error("--max-neighbours: must be >= 0 (0 = unlimited), got " + std::to_string(max_neighbours));
}

std::string ModelParams::describe() const {
    std::ostringstream o;
    o << sizes.describe() << " omega*=" << omega_star / pi << "pi p_c=" << p_c << " z_min=" << z_min << " gap=" << gap
      << " m=" << (max_neighbours ? std::to_string(max_neighbours) : std::string("unlimited"))
      << " include_next=" << to_string(include_next) << " redistribute=" << to_string(redistribution)
      << " gap_scaling=" << to_string(gap_scaling);
    return o.str();
}

void CellScratch::grow(std::size_t n) {
    if (r_p.size() >= n) return;
    const std::size_t size = std::max<std::size_t>(64, 2 * n);
    r_p.resize(size);
    d_s.resize(size);
    omega.resize(size);
}

Granocentric::Granocentric(const ModelParams& p) : p_(p) {
    p_.validate();
    gap_ = make_gap_law(p_.gap);
}

Cell Granocentric::cell(CellStream& stream, CellScratch& s) const {
    // The gap law is dispatched once per cell, so the neighbour loop inlines the common laws.
    const GapInlineForm form = gap_->inline_form();
    switch (form.kind) {
        case GapInlineForm::rayleigh:
            return cell_with(stream, s, [scale = form.parameter](Rng& rng) { return sample_rayleigh_zig(rng, scale); });
        case GapInlineForm::uniform:
            return cell_with(stream, s, [max = form.parameter](Rng& rng) { return max * rng.uniform(); });
        case GapInlineForm::none: break;
    }
    return cell_with(stream, s, [law = gap_.get()](Rng& rng) { return law->sample(rng); });
}

template <class DrawGap>
Cell Granocentric::cell_with(CellStream& stream, CellScratch& s, DrawGap draw_gap) const {
    Rng& rng = stream.rng;
    Cell c;
    c.r_c = stream.size(rng);                                                 // (i) the centre
    const int m = p_.max_neighbours, z_min = p_.z_min;
    const double omega_star = p_.omega_star, p_c = p_.p_c, r_c = c.r_c;
    const bool pair_scaling = p_.gap_scaling == GapScaling::pair;
    constexpr std::size_t chunk = 8;

    // Steps (i)-(v): take potential neighbours until the running sum of Omega reaches Omega*.
    // k = #{j : cumsum_j < Omega*} is then the index j of the neighbour that crossed. Omega is
    // computed for a chunk of 8 at a time (a loop the compiler vectorises); only the neighbours
    // up to the crossing one are consumed, the rest stay for the next cell.
    double running = 0;
    int contacts_before = 0, j = 0;  // contacts among neighbours 0..j-1
    bool crossing_is_contact = false, crossed = false;
    while (!crossed && !(m > 0 && j >= m)) {
        if (stream.filled - stream.next < chunk) {  // refill the neighbour sequence in batches
            const std::size_t keep = stream.filled - stream.next;
            for (std::size_t i = 0; i < keep; ++i) {
                stream.radius[i] = stream.radius[stream.next + i];
                stream.uniform[i] = stream.uniform[stream.next + i];
                stream.gap[i] = stream.gap[stream.next + i];
            }
            stream.size.fill(rng, stream.radius + keep, CellStream::batch - keep);                           // (i)
            for (std::size_t i = keep; i < CellStream::batch; ++i) stream.uniform[i] = rng.uniform();       // (ii)
            for (std::size_t i = keep; i < CellStream::batch; ++i) stream.gap[i] = draw_gap(rng);           // (iii)
            stream.next = 0;
            stream.filled = CellStream::batch;
        }
        s.grow(std::size_t(j) + chunk);
        double* r_p = s.r_p.data() + j;
        double* d_s = s.d_s.data() + j;
        double* omega = s.omega.data() + j;
        bool contact[chunk];
        const double* radius = stream.radius + stream.next;
        const double* uniform = stream.uniform + stream.next;
        const double* gap = stream.gap + stream.next;
        for (std::size_t t = 0; t < chunk; ++t) {
            contact[t] = j + int(t) < z_min || uniform[t] <= p_c;                         // (ii)
            double ds = contact[t] ? 0.0 : gap[t];                                         // (iii)
            if (pair_scaling) ds *= 0.5 * (r_c + radius[t]);
            r_p[t] = radius[t];
            d_s[t] = ds;
        }
        solid_angles(r_c, r_p, d_s, omega, chunk);                                         // (iv), Eq. 4
        std::size_t t = 0;
        for (; t < chunk; ++t) {
            if (m > 0 && j == m) break;
            running += omega[t];
            if (running >= omega_star) { crossed = true; crossing_is_contact = contact[t]; ++t; break; }
            contacts_before += contact[t];
            ++j;
        }
        stream.next += t;
    }
    c.n_b = j;
    c.z = contacts_before;
    c.saturated = !crossed;
    if (crossed) {                                                            // (v)
        bool include = p_.include_next == IncludeNext::always;
        if (p_.include_next == IncludeNext::random) include = rng.uniform() < 0.5;
        if (include) { ++c.n_b; c.z += crossing_is_contact; }
    }
    close_cell(c, s.r_p.data(), s.d_s.data(), s.omega.data());
    return c;
}

void Granocentric::close_cell(Cell& c, const double* r_p, const double* d_s, const double* omega) const {
    const int n = c.n_b;
    double omega_tot = 0;
    for (int i = 0; i < n; ++i) omega_tot += omega[i];                      // (vi)
    c.omega_tot = omega_tot;
    c.valid = n >= 2;  // one cone of 4 pi (or none) always passes the asymptote (granocentric.md §2)
    double v_c = INFINITY;
    if (c.valid) {
        // Omega_i + Delta Omega_i = mul * Omega_i + add; proportional (the paper's step (vi)):
        // Delta Omega_i = (4 pi - Omega_tot) Omega_i / Omega_tot, i.e. mul = 4 pi / Omega_tot.
        double mul = 1.0, add = 0.0;
        if (p_.redistribution == Redistribution::proportional) mul = 4.0 * pi / omega_tot;
        else if (p_.redistribution == Redistribution::equal) add = (4.0 * pi - omega_tot) / n;
        bool inside = true;
        v_c = capped_cone_volumes(c.r_c, r_p, d_s, omega, n, mul, add, inside);  // (vii), Eqs. 5 and 7
        c.valid = inside && std::isfinite(v_c);
    }
    c.v_c = c.valid ? v_c : INFINITY;
    c.phi_local = c.valid ? (4.0 / 3.0) * pi * c.r_c * c.r_c * c.r_c / v_c : 0.0;
}

}  // namespace sizetopo::model
