// The fast path of the modified granocentric model (Liu, Chen, Wu & Li, arXiv:1805.12391,
// Results, steps (i)-(vii), Eqs. 4-7): the stream's neighbour sequence drawn in vectorised
// batches, Eq. 4 for eight neighbours at a time, Eqs. 5 and 7 over all of a cell's neighbours at
// once. One variant per SIMD level (core/simd.hpp), all computing the same bits.
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <vector>
#include "core/simd.hpp"
#include "core/vector_math.hpp"
#include "model/geometry.hpp"
#include "model/granocentric.hpp"

namespace sizetopo::model {

void CellScratch::grow(std::size_t n) {
    if (r_p.size() >= n) return;
    const std::size_t size = std::max<std::size_t>(64, 2 * n);
    r_p.resize(size);
    d_s.resize(size);
    omega.resize(size);
    visible.resize(size);
    contact.resize(size);
}

namespace {
constexpr double pi = std::numbers::pi;
constexpr std::size_t chunk = CellStream::chunk;

/// What the kernels need of the model, unpacked once per call.
struct FastParams {
    double omega_star, p_c;
    int z_min, max_neighbours;
    bool pair_scaling;
    IncludeNext include_next;
    Redistribution redistribution;
    GapInlineForm gap_form;
    const GapLaw* gap;
};

// Draws CellStream::batch more entries of the neighbour sequence behind the unconsumed ones.
SIZETOPO_KERNEL void refill_body(CellStream& st, const FastParams& p) {
    constexpr std::size_t B = CellStream::batch;
    const std::size_t keep = st.filled - st.next;  // < chunk: refills happen only then
    std::memmove(st.radius, st.radius + st.next, keep * sizeof(double));
    std::memmove(st.uniform, st.uniform + st.next, keep * sizeof(double));
    std::memmove(st.gap, st.gap + st.next, keep * sizeof(double));
    double* __restrict uniform = st.uniform + keep;
    double* __restrict gap = st.gap + keep;
    st.size.fill(st.lanes, st.rng, st.radius + keep, B);  // (i) radii
    alignas(64) std::uint64_t bits[B];
    st.lanes.fill(bits, B);
    // (ii) the contact uniform U; (iii) for U > p_c, V = (U - p_c) / (1 - p_c) is uniform on
    // (0, 1]: clamped there (for U <= p_c, where the gap is not used), it is the gap's draw.
    const double p_c = p.p_c, inv_span = p.p_c < 1.0 ? 1.0 / (1.0 - p.p_c) : 0.0;
    for (std::size_t i = 0; i < B; ++i) {
        const double u = uniform_from_bits(bits[i]);
        uniform[i] = u;
        gap[i] = std::min(std::max((u - p_c) * inv_span, 0x1p-60), 1.0);
    }
    switch (p.gap_form.kind) {
        case GapInlineForm::rayleigh: {  // S sqrt(-2 ln V), the Rayleigh law of scale S (Q(1 - V))
            const double scale = p.gap_form.parameter;
            for (std::size_t i = 0; i < B; ++i) gap[i] = scale * std::sqrt(std::max(0.0, -2.0 * vmath::log(gap[i])));
            break;
        }
        case GapInlineForm::uniform: {  // uniform on (0, MAX]
            const double max = p.gap_form.parameter;
            for (std::size_t i = 0; i < B; ++i) gap[i] = max * gap[i];
            break;
        }
        case GapInlineForm::none:
            for (std::size_t i = 0; i < B; ++i) gap[i] = p.gap->quantile(gap[i]);
            break;
    }
    st.next = 0;
    st.filled = keep + B;
}
SIZETOPO_VARIANTS(refill_kernel, refill_body, (CellStream& st, const FastParams& p), (st, p))

// Steps (vi)-(vii) given the cell's Omega_tot (the running sum of its n_b solid angles); `padded`:
// the arrays are readable up to n_b rounded up to 8 (the scratch, written in chunks of 8).
template <int W, bool padded>
SIZETOPO_KERNEL void close_body(const FastParams& p, Cell& c, const double* r_p, const double* d_s, const double* omega,
                                double omega_tot, double* visible) {
    const int n = c.n_b;
    c.omega_tot = omega_tot;                                                // (vi)
    c.valid = n >= 2;  // one cone of 4 pi (or none) always passes the asymptote (docs/model.md, "Validity")
    double v_c = INFINITY;
    if (c.valid) {
        // Omega_i + Delta Omega_i = mul * Omega_i + add; proportional (the paper's step (vi)):
        // Delta Omega_i = (4 pi - Omega_tot) Omega_i / Omega_tot, i.e. mul = 4 pi / Omega_tot.
        double mul = 1.0, add = 0.0;
        const double* cones = omega;
        if (p.redistribution == Redistribution::proportional) mul = 4.0 * pi / omega_tot;
        else if (p.redistribution == Redistribution::equal) add = (4.0 * pi - omega_tot) / n;
        else if (p.redistribution == Redistribution::occlusion) {
            // the shadowed caps, then scaled to fill 4 pi (`visible` is as long as the other
            // arrays: padded, its entries past n are finite leftovers, and masked)
            mul = 4.0 * pi / occluded_solid_angles(n, d_s, omega, visible);
            cones = visible;
        }
        bool inside = true;
        v_c = capped_cone_volumes<W, padded>(c.r_c, r_p, d_s, cones, n, mul, add, inside);  // (vii), Eqs. 5 and 7
        c.valid = inside && std::isfinite(v_c);
    }
    c.v_c = c.valid ? v_c : INFINITY;
    c.phi_local = c.valid ? (4.0 / 3.0) * pi * c.r_c * c.r_c * c.r_c / v_c : 0.0;  // (vii)
}

// Steps (ii)-(iv) for the next `chunk` potential neighbours of a centre r_c, branch-free so that
// the compiler vectorises it: the first `forced` are contacts by z_min, the others by their
// uniform; pair scaling multiplies the gap by (r_c + r_p) / 2 (pair_half = 0.5, pair_one = 0),
// absolute gaps by exactly 1 (pair_half = 0, pair_one = 1).
SIZETOPO_KERNEL void evaluate_chunk(double r_c, std::int64_t forced, double p_c, double pair_one, double pair_half,
                                    const double* __restrict radius, const double* __restrict uniform,
                                    const double* __restrict gap, double* __restrict r_p, double* __restrict d_s,
                                    double* __restrict omega, std::uint64_t* __restrict contact) {
#pragma GCC unroll 1  // (left to the loop vectoriser: unrolled first, GCC 12 would not vectorise it)
    for (std::size_t t = 0; t < chunk; ++t) {
        const bool is_contact = (std::int64_t(t) < forced) | (uniform[t] <= p_c);          // (ii)
        const double pair = pair_one + pair_half * (r_c + radius[t]);
        const double ds = is_contact ? 0.0 : gap[t] * pair;                                  // (iii)
        r_p[t] = radius[t];
        d_s[t] = ds;
        contact[t] = is_contact;
        omega[t] = solid_angle(r_c, radius[t], ds);                                          // (iv), Eq. 4
    }
}

template <int W>
SIZETOPO_KERNEL void cells_body(const FastParams& p, CellStream& st, CellScratch& sc, Cell* out, std::size_t count) {
    // the parameters as locals, kept in registers (the stores below cannot change them)
    const double omega_star = p.omega_star, p_c = p.p_c;
    const int z_min = p.z_min, limit = p.max_neighbours > 0 ? p.max_neighbours : INT_MAX;
    const bool always_next = p.include_next == IncludeNext::always, random_next = p.include_next == IncludeNext::random;
    const double pair_half = p.pair_scaling ? 0.5 : 0.0, pair_one = p.pair_scaling ? 0.0 : 1.0;
    for (std::size_t n = 0; n < count; ++n) {
        Cell& c = out[n];
        c = Cell{};
        if (st.filled == st.next) SIZETOPO_DISPATCH(refill_kernel, st, p);
        c.r_c = st.centre ? (*st.centre)(st.rng) : st.radius[st.next];  // (i) the centre (its own law: neighbour_bias)
        const bool heads = st.uniform[st.next] < 0.5;        // (v)'s Bernoulli(1/2), from the same entry
        ++st.next;
        const double r_c = c.r_c;

        // Steps (i)-(v): take potential neighbours until the running sum of Omega reaches
        // Omega*. k = #{j : cumsum_j < Omega*} is then the index j of the neighbour that crossed.
        // Omega is computed for a chunk of 8 at a time (vectorised); only the neighbours up to
        // the crossing one are consumed, the rest stay for the next cell.
        double running = 0, running_with_crossing = 0;
        int j = 0, contacts = 0;  // contacts among neighbours 0..j-1
        bool crossed = false, crossing_is_contact = false;
        while (!crossed && j < limit) {
            if (st.filled - st.next < chunk) SIZETOPO_DISPATCH(refill_kernel, st, p);
            sc.grow(std::size_t(j) + chunk);
            const double* omega = sc.omega.data() + j;
            const std::uint64_t* contact = sc.contact.data() + j;
            evaluate_chunk(r_c, z_min - j, p_c, pair_one, pair_half, st.radius + st.next, st.uniform + st.next,
                           st.gap + st.next, sc.r_p.data() + j, sc.d_s.data() + j, sc.omega.data() + j, sc.contact.data() + j);
            const std::size_t usable = std::min<std::size_t>(chunk, std::size_t(limit - j));
            std::size_t t = 0;
            for (; t < usable; ++t) {                                                          // (v)
                const double after = running + omega[t];
                if (after >= omega_star) {
                    crossed = true;
                    crossing_is_contact = contact[t];
                    running_with_crossing = after;
                    ++t;
                    break;
                }
                running = after;
                contacts += int(contact[t]);
            }
            j += int(t) - crossed;
            st.next += t;
        }
        c.n_b = j;
        c.z = contacts;
        c.saturated = !crossed;
        double omega_tot = running;
        if (crossed && (always_next || (random_next && heads))) {                               // (v)
            ++c.n_b;
            c.z += crossing_is_contact;
            omega_tot = running_with_crossing;
        }
        close_body<W, true>(p, c, sc.r_p.data(), sc.d_s.data(), sc.omega.data(), omega_tot, sc.visible.data());
    }
}
// (W: the lanes of one register, for the Pack<W> code of Eq. 7)
#define SIZETOPO_CELLS_PARAMS (const FastParams& p, CellStream& st, CellScratch& sc, Cell* out, std::size_t count)
void cells_kernel_baseline SIZETOPO_CELLS_PARAMS { cells_body<2>(p, st, sc, out, count); }
SIZETOPO_TARGET_AVX2 void cells_kernel_avx2 SIZETOPO_CELLS_PARAMS { cells_body<4>(p, st, sc, out, count); }
SIZETOPO_TARGET_AVX512 void cells_kernel_avx512 SIZETOPO_CELLS_PARAMS { cells_body<8>(p, st, sc, out, count); }
#undef SIZETOPO_CELLS_PARAMS

FastParams fast_params(const ModelParams& m, const GapLaw& gap) {
    return {m.omega_star, m.p_c, m.z_min, m.max_neighbours, m.gap_scaling == GapScaling::pair,
            m.include_next, m.redistribution, gap.inline_form(), &gap};
}
}  // namespace

void Granocentric::cells(CellStream& stream, CellScratch& scratch, Cell* out, std::size_t count) const {
    const FastParams p = fast_params(p_, *gap_);
    SIZETOPO_DISPATCH(cells_kernel, p, stream, scratch, out, count);
}

void Granocentric::refill(CellStream& stream) const {
    const FastParams p = fast_params(p_, *gap_);
    SIZETOPO_DISPATCH(refill_kernel, stream, p);
}

Cell Granocentric::cell(CellStream& stream, CellScratch& scratch) const {
    Cell c;
    cells(stream, scratch, &c, 1);
    return c;
}

void Granocentric::close_cell(Cell& c, const double* r_p, const double* d_s, const double* omega) const {
    double omega_tot = 0;
    for (int i = 0; i < c.n_b; ++i) omega_tot += omega[i];
    std::vector<double> visible(p_.redistribution == Redistribution::occlusion ? std::size_t(std::max(c.n_b, 0)) : 0);
    close_body<1, false>(fast_params(p_, *gap_), c, r_p, d_s, omega, omega_tot, visible.data());
}

}  // namespace sizetopo::model
