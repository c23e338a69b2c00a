// Arc clipping on the sphere of directions and the Stokes boundary integrals of one cell
// (docs/tessellation-method.md, sections 2 and 3).
#include "tess/spherical_arcs.hpp"
#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <numbers>
#include <Eigen/Geometry>

namespace sizetopo::tess {

// QUADPACK qk15 (Piessens et al. 1983): Kronrod nodes and weights, and the embedded 7-point Gauss weights.
const double GaussKronrod15::nodes[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
const double GaussKronrod15::kronrod_weights[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
const double GaussKronrod15::gauss_weights[4] = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
// Two sites whose difference on the circle is below this (relative to their size) tie there.
constexpr double tie_tolerance = 1e-11;
// Accept a Kronrod estimate when |K15 - G7| is below this fraction of ∫|integrand|; the K15
// error itself is then orders of magnitude smaller.
constexpr double quadrature_tolerance = 1e-9;
constexpr int max_bisection_depth = 12;
// An arc whose midpoint is beaten by another site by more than this (relative) is spurious.
constexpr double spurious_arc_tolerance = 1e-9;

// 8-point Gauss-Legendre on [-1, 1] (nodes symmetric; positive half).
constexpr double gl8_nodes[4] = {0.183434642495649804939476142360184, 0.525532409916328985817739049189246,
                                 0.796666477413626739591553936475831, 0.960289856497536231683560868569473};
constexpr double gl8_weights[4] = {0.362683783378361982965150449277196, 0.313706645877887287337962201986601,
                                   0.222381034453374470544355994426241, 0.101228536290376259152531354309962};

// 4-point Gauss-Legendre on [-1, 1] (positive half).
constexpr double gl4_nodes[2] = {0.339981043584856264802665759103245, 0.861136311594052575223946488892810};
constexpr double gl4_weights[2] = {0.652145154862546142626936050778001, 0.347854845137453857373063949221999};

// Integrand of the face area in q = h: f(q) = sqrt(2 b q + c) / q^3 with c = alpha^2 - b^2
// (dA = h^-3 sqrt(h^2 + |a|^2 - (a·w)^2) dΩ, §1; with u = â·w, h^2 + alpha^2 (1 - u^2) = 2 b h + c).
inline double area_density_q(double b, double c, double q) { return std::sqrt(std::max(0.0, 2.0 * b * q + c)) / (q * q * q); }

// Mean of f over [lo, hi] by 8-point Gauss-Legendre (no division by hi - lo, which may be 0).
double gl8_area_mean(double b, double c, double lo, double hi) {
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    double s = 0.0;
    for (int i = 0; i < 4; ++i)
        s += gl8_weights[i] * (area_density_q(b, c, mid - half * gl8_nodes[i]) + area_density_q(b, c, mid + half * gl8_nodes[i]));
    return 0.5 * s;
}

struct Interval { double lo, hi; };

// One side (u or v) of an arc: the site's components in the circle's frame.
struct Side {
    double an, ae1, ae2;  // a·n, a·e1, a·e2
    double alpha, b, h0;  // |a|, b, h at the pole â
    AreaDensity area;
};

}  // namespace

AreaDensity::AreaDensity(double alpha_, double b_) : alpha(alpha_), b(b_) {
    h0 = alpha + b;
    c = (alpha - b) * (alpha + b);
    if (c <= 1e-12 * alpha * alpha) kind = Kind::paraboloid;
    else if (c >= 0.05 * alpha * alpha) kind = Kind::closed_form;
    else kind = Kind::panels;
    sc = std::sqrt(std::max(c, 0.0));
    sp0 = std::sqrt(std::max(0.0, 2.0 * b * h0 + c));
    inv_2c = kind == Kind::closed_form ? 0.5 / c : 0.0;
    pole_term = (2.0 * b * h0 + c) * sp0 / (h0 * h0);
}

double AreaDensity::mean(double h) const {
    if (h0 <= 1.02 * h) {
        // Short range (near the face's pole), where the closed form would cancel: 4-point
        // Gauss-Legendre on [h, h0], whose error is ~ (0.01)^8 relative.
        const double mid = 0.5 * (h + h0), half = 0.5 * (h0 - h);
        return 0.5 * (gl4_weights[0] * (area_density_q(b, c, mid - half * gl4_nodes[0]) + area_density_q(b, c, mid + half * gl4_nodes[0])) +
                      gl4_weights[1] * (area_density_q(b, c, mid - half * gl4_nodes[1]) + area_density_q(b, c, mid + half * gl4_nodes[1])));
    }
    double integral;
    switch (kind) {
        case Kind::paraboloid:
            // c = 0 (the floor as an object): f = sqrt(2b) q^-5/2.
            integral = (2.0 / 3.0) * std::sqrt(2.0 * b) * (std::pow(h, -1.5) - std::pow(h0, -1.5));
            break;
        case Kind::closed_form: {
            // ∫ sqrt(P)/q^3 dq, P = 2bq + c, by two reductions and
            // ∫ dq / (q sqrt(P)) = c^-1/2 ln|(sqrt P - sqrt c)/(sqrt P + sqrt c)|; the two logarithms of
            // the difference I(h0) - I(h) are merged into one.
            const double p = 2.0 * b * h + c, sp = std::sqrt(p);
            const double t1 = (p * sp / (h * h) - pole_term) * inv_2c;
            const double t2 = b * (sp0 / h0 - sp / h) * inv_2c;
            const double ratio = (sp + sc) / (sp0 + sc);
            const double dj = std::log(h0 / h * ratio * ratio) / sc;
            integral = t1 + t2 - b * b * dj * inv_2c;
            break;
        }
        case Kind::panels:
        default: {
            if (h0 <= 1.5 * h) return gl8_area_mean(b, c, h, h0);
            // Nearly degenerate c (extreme size ratios): geometric panels of ratio <= 1.5.
            const int panels = static_cast<int>(std::ceil(std::log(h0 / h) / std::log(1.5)));
            const double step = std::pow(h0 / h, 1.0 / panels);
            integral = 0.0;
            double lo = h;
            for (int k = 0; k < panels; ++k) {
                const double hi = (k + 1 == panels) ? h0 : lo * step;
                integral += gl8_area_mean(b, c, lo, hi) * (hi - lo);
                lo = hi;
            }
        }
    }
    return integral / (h0 - h);
}

double mean_area_density(double alpha, double b, double h) { return AreaDensity(alpha, b).mean(h); }

void CellAccumulator::reset(std::size_t n_sites) {
    cone_volume.assign(n_sites, 0.0);
    area.assign(n_sites, 0.0);
    solid_angle.assign(n_sites, 0.0);
    has_arc.assign(n_sites, 0);
    h_min = std::numeric_limits<double>::infinity();
    open = false;
    pairs.clear();
}

void CellAccumulator::finalize() {
    std::sort(pairs.begin(), pairs.end(), [](const PairSums& a, const PairSums& b) { return a.u != b.u ? a.u < b.u : a.v < b.v; });
    for (const PairSums& p : pairs) {
        cone_volume[static_cast<std::size_t>(p.u)] += p.volume_u;
        cone_volume[static_cast<std::size_t>(p.v)] += p.volume_v;
        area[static_cast<std::size_t>(p.u)] += p.area_u;
        area[static_cast<std::size_t>(p.v)] += p.area_v;
        solid_angle[static_cast<std::size_t>(p.u)] += p.solid_u;
        solid_angle[static_cast<std::size_t>(p.v)] += p.solid_v;
    }
}

void SiteCache::build(std::span<const Site> sites) {
    norm_a.resize(sites.size());
    for (std::size_t k = 0; k < sites.size(); ++k) norm_a[k] = sites[k].a.norm();
}

PairOutcome integrate_pair(std::span<const Site> sites, const SiteCache& cache, int u, int v,
                           std::span<const int> constraints, bool all_sites, CellAccumulator& acc) {
    PairOutcome outcome;
    const Site& su = sites[u];
    const Site& sv = sites[v];
    // The circle h_u = h_v on S^2: n·w = c with n = (a_u - a_v)/|a_u - a_v|; F_u lies on n·w >= c.
    const Vec3 d = su.a - sv.a;
    const double len = d.norm();
    if (!(len > 0.0)) return outcome;
    const Vec3 n = d / len;
    const double c = (sv.b - su.b) / len;
    if (!(std::abs(c) < 1.0)) return outcome;
    const double rho = std::sqrt((1.0 - c) * (1.0 + c));
    const Vec3 helper = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 e1 = (helper - helper.dot(n) * n).normalized();
    const Vec3 e2 = n.cross(e1);  // (e1, e2, n) right-handed: increasing psi keeps F_u on the left
    // w(psi) = c n + rho (cos psi e1 + sin psi e2)

    thread_local std::vector<Interval> allowed, clipped;
    allowed.assign(1, Interval{0.0, two_pi});
    const std::size_t n_constraints = all_sites ? sites.size() : constraints.size();
    for (std::size_t idx = 0; idx < n_constraints; ++idx) {
        const int k = all_sites ? static_cast<int>(idx) : constraints[idx];
        if (k == u || k == v) continue;
        const Site& sk = sites[k];
        // h_u - h_k on the circle = p0 + p1 cos psi + p2 sin psi, must be >= 0.
        const Vec3 dk = su.a - sk.a;
        const double p0 = c * dk.dot(n) + (su.b - sk.b);
        const double p1 = rho * dk.dot(e1), p2 = rho * dk.dot(e2);
        const double amplitude = std::hypot(p1, p2);
        const double tol = tie_tolerance * (cache.norm_a[u] + cache.norm_a[k] + std::abs(su.b) + std::abs(sk.b));
        if (amplitude <= tol && std::abs(p0) <= tol) {
            // (a_k, b_k) = (1 - mu)(a_u, b_u) + mu (a_v, b_v): the three tie on the whole circle.
            const double mu = dk.dot(d) / (len * len);
            if (mu > 0.0 && mu < 1.0) continue;  // k is the middle one: its face is degenerate
            outcome.redirected = true;
            outcome.redirect_u = mu <= 0.0 ? k : u;
            outcome.redirect_v = mu <= 0.0 ? v : k;
            return outcome;
        }
        if (amplitude <= tol) {
            if (p0 < 0.0) return outcome;
            continue;
        }
        const double gamma = -p0 / amplitude;  // need cos(psi - theta) >= gamma
        if (gamma <= -1.0) continue;
        if (gamma >= 1.0) return outcome;
        const double theta = std::atan2(p2, p1);
        const double beta = std::acos(gamma);
        double lo = theta - beta;
        lo -= two_pi * std::floor(lo / two_pi);
        const double hi = lo + 2.0 * beta;
        Interval pieces[2] = {{lo, std::min(hi, two_pi)}, {0.0, hi - two_pi}};
        const int n_pieces = hi > two_pi ? 2 : 1;
        clipped.clear();
        for (const Interval& cur : allowed)
            for (int p = 0; p < n_pieces; ++p) {
                const double a = std::max(cur.lo, pieces[p].lo), b = std::min(cur.hi, pieces[p].hi);
                if (b > a) clipped.push_back({a, b});
            }
        allowed.swap(clipped);
        if (allowed.empty()) return outcome;
    }

    if (cache.norm_a[u] == 0.0 || cache.norm_a[v] == 0.0) {  // an arc of the infinity site
        acc.open = true;
        return outcome;
    }
    const Side side[2] = {
        {su.a.dot(n), su.a.dot(e1), su.a.dot(e2), cache.norm_a[u], su.b, cache.norm_a[u] + su.b, AreaDensity(cache.norm_a[u], su.b)},
        {sv.a.dot(n), sv.a.dot(e1), sv.a.dot(e2), cache.norm_a[v], sv.b, cache.norm_a[v] + sv.b, AreaDensity(cache.norm_a[v], sv.b)},
    };

    // Boundary 1-forms per unit psi, for faces u (+) and v (-):
    //   volume: G dφ with G = (h^-2 - h0^-2)/(2|a|) and dφ = â·(w × dw)/(1 - u^2), u = â·w;
    //           (1 - u) cancels analytically, leaving (h0 + h) / (2 h^2 h0^2) · a·(w × w') / (|a| + a·w).
    //   area:   Ā dφ with Ā(u) = ∫_u^1 g, i.e. mean_area_density · a·(w × w') / (|a| + a·w).
    //   solid angle: (1 - u) dφ (dΩ = du dφ integrated from the pole), i.e. a·(w × w') / (|a| + a·w).
    // a·(w × w') = rho^2 a·n - c rho a·E(psi), E = cos psi e1 + sin psi e2.
    // The adaptive subdivision is driven by the volume and area alone (n_checked): the solid
    // angle's integrand is the area's without its h factor, smoother, and leaving it out keeps
    // the volumes and areas bit for bit those of tessellations made before it was added.
    using Values = std::array<double, 6>;  // volume_u, volume_v, area_u, area_v, solid_u, solid_v
    constexpr int n_values = 6, n_checked = 4;
    auto integrand = [&](double psi, Values& out, Values& abs_out) {
        const double cs = std::cos(psi), sn = std::sin(psi);
        for (int s = 0; s < 2; ++s) {
            const Side& sd = side[s];
            const double a_e = sd.ae1 * cs + sd.ae2 * sn;
            const double a_w = c * sd.an + rho * a_e;
            const double h = a_w + sd.b;
            const double cross = rho * (rho * sd.an - c * a_e);
            const double denom = sd.alpha + a_w;
            const double sign = s == 0 ? 1.0 : -1.0;
            const double vol = sign * (sd.h0 + h) / (2.0 * h * h * sd.h0 * sd.h0) * cross / denom;
            const double area = sign * sd.area.mean(h) * cross / denom;
            const double solid = sign * cross / denom;
            out[s] = vol;
            out[2 + s] = area;
            out[4 + s] = solid;
            abs_out[s] = std::abs(vol);
            abs_out[2 + s] = std::abs(area);
            abs_out[4 + s] = std::abs(solid);  // kept defined, though only n_checked values are checked
        }
    };
    Values total{};
    auto kronrod = [&](double lo, double hi, Values& k15, Values& g7, Values& k_abs) {
        const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
        Values f, fa, f2, fa2;
        k15.fill(0.0); g7.fill(0.0); k_abs.fill(0.0);
        integrand(mid, f, fa);
        for (int j = 0; j < n_values; ++j) {
            k15[j] = GaussKronrod15::kronrod_weights[7] * f[j];
            g7[j] = GaussKronrod15::gauss_weights[3] * f[j];
            k_abs[j] = GaussKronrod15::kronrod_weights[7] * fa[j];
        }
        for (int i = 0; i < 7; ++i) {
            const double x = half * GaussKronrod15::nodes[i];
            integrand(mid - x, f, fa);
            integrand(mid + x, f2, fa2);
            for (int j = 0; j < n_values; ++j) {
                k15[j] += GaussKronrod15::kronrod_weights[i] * (f[j] + f2[j]);
                k_abs[j] += GaussKronrod15::kronrod_weights[i] * (fa[j] + fa2[j]);
                if (i % 2 == 1) g7[j] += GaussKronrod15::gauss_weights[i / 2] * (f[j] + f2[j]);
            }
        }
        for (int j = 0; j < n_values; ++j) { k15[j] *= half; g7[j] *= half; k_abs[j] *= half; }
    };
    auto adaptive = [&](auto&& self, double lo, double hi, int depth) -> void {
        Values k15, g7, k_abs;
        kronrod(lo, hi, k15, g7, k_abs);
        double err = 0.0;
        for (int j = 0; j < n_checked; ++j) err = std::max(err, std::abs(k15[j] - g7[j]) / (k_abs[j] + 1e-300));
        if (err <= quadrature_tolerance || depth >= max_bisection_depth) {
            for (int j = 0; j < n_values; ++j) total[j] += k15[j];
            return;
        }
        const double mid = 0.5 * (lo + hi);
        self(self, lo, mid, depth + 1);
        self(self, mid, hi, depth + 1);
    };

    // h along the arc: h(psi) = H0 + amp cos(psi - phase); its minimum gives the farthest point.
    const double h_centre = su.b + c * side[0].an;
    const double h_amp = rho * std::hypot(side[0].ae1, side[0].ae2);
    const double h_phase = std::atan2(side[0].ae2, side[0].ae1);
    std::sort(allowed.begin(), allowed.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
    bool any = false;
    const double owner_tol = spurious_arc_tolerance * (cache.norm_a[u] + std::abs(su.b));
    for (const Interval& arc : allowed) {
        if (!(arc.hi > arc.lo)) continue;
        // Degenerate input (all b = 0: every site meets at w = 0 in the power diagram) makes
        // CGAL perturb symbolically; evaluated without the perturbation, a triangulation link can
        // leave measure-zero spurious pieces far from the cell. A genuine arc's midpoint is on the
        // cell boundary: no site may beat h_u there.
        const double mid = 0.5 * (arc.lo + arc.hi);
        const Vec3 w_mid = c * n + rho * (std::cos(mid) * e1 + std::sin(mid) * e2);
        const double h_mid = su.a.dot(w_mid) + su.b;
        bool spurious = false;
        for (const Site& sk : sites)
            if (sk.a.dot(w_mid) + sk.b > h_mid + owner_tol) { spurious = true; break; }
        if (spurious) continue;
        any = true;
        adaptive(adaptive, arc.lo, arc.hi, 0);
        double h_lo = std::min(h_centre + h_amp * std::cos(arc.lo - h_phase), h_centre + h_amp * std::cos(arc.hi - h_phase));
        double lowest = h_phase + std::numbers::pi;  // where cos(psi - phase) = -1
        lowest -= two_pi * std::floor((lowest - arc.lo) / two_pi);  // first such psi >= arc.lo
        if (lowest <= arc.hi) h_lo = h_centre - h_amp;
        acc.h_min = std::min(acc.h_min, h_lo);
    }
    if (!any) return outcome;
    acc.has_arc[u] = acc.has_arc[v] = 1;
    acc.pairs.push_back({u, v, total[0] / 3.0, total[1] / 3.0, total[2], total[3], total[4], total[5]});
    return outcome;
}

}  // namespace sizetopo::tess
