// Streaming statistics of Monte Carlo cells: merges, histograms, profiles.
#include "model/cell_statistics.hpp"
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>
#include "core/error.hpp"
#include "core/vector_math.hpp"

namespace sizetopo::model {

void Moments::merge(const Moments& o) {
    if (o.n == 0) return;
    if (n == 0) { *this = o; return; }
    const double total = n + o.n, mean_a = mean(), d = o.mean() - mean_a;
    const double m2_total = m2() + o.m2() + d * d * n * o.n / total;
    shift = mean_a + d * o.n / total;
    sum = 0;
    sum_sq = m2_total;
    n = total;
}
double Moments::sd() const { return std::sqrt(variance()); }
double Moments::sem() const { return n > 1 ? std::sqrt(variance() / n) : 0.0; }


void CountHistogram::merge(const CountHistogram& o) {
    if (o.counts.size() > counts.size()) counts.resize(o.counts.size(), 0);
    for (std::size_t i = 0; i < o.counts.size(); ++i) counts[i] += o.counts[i];
}
std::uint64_t CountHistogram::total() const {
    std::uint64_t t = 0;
    for (auto c : counts) t += c;
    return t;
}

BinnedHistogram::BinnedHistogram(double lo_, double hi_, int bins, bool log10_)
    : lo(lo_), hi(hi_), log10(log10_), scale(double(bins) / (hi_ - lo_)), counts(std::size_t(bins), 0) {}
double BinnedHistogram::log10_of(double x) {
    // vmath::log (within 1 ulp, several times faster than std::log10, and vectorised for batches)
    constexpr double inv_ln10 = 0.43429448190325182765;
    return x >= DBL_MIN && x <= DBL_MAX ? vmath::log(x) * inv_ln10 : std::log10(x);
}
void BinnedHistogram::add(double x) { add_on_axis(log10 ? log10_of(x) : x); }
void BinnedHistogram::add_on_axis(double t) {
    if (!(t >= lo)) { ++underflow; return; }  // also NaN and -inf
    const double f = (t - lo) * scale;
    if (!(f < double(counts.size()))) { ++overflow; return; }
    ++counts[std::size_t(f)];
}
void BinnedHistogram::merge(const BinnedHistogram& o) {
    for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += o.counts[i];
    underflow += o.underflow;
    overflow += o.overflow;
}
double BinnedHistogram::edge(std::size_t i) const {
    const double t = lo + (hi - lo) * double(i) / double(counts.size());
    return log10 ? std::pow(10.0, t) : t;
}
std::uint64_t BinnedHistogram::total() const {
    std::uint64_t t = underflow + overflow;
    for (auto c : counts) t += c;
    return t;
}

int ProfileBinning::index(double r) const {
    if (!(r >= lo) || !(r < hi)) return -1;
    return std::min(bins - 1, int((r - lo) / (hi - lo) * bins));
}
void ProfileBinning::validate() const {
    if (!(lo >= 0) || !(hi > lo) || !std::isfinite(hi))
        usage_error("--r-range: expected 0 <= lo < hi, got " + std::to_string(lo) + "," + std::to_string(hi));
    if (bins < 1 || bins > 100000) usage_error("--bins: expected 1..100000, got " + std::to_string(bins));
}

ProfileBinning default_binning(const SizeDistribution& d, int bins) {
    ProfileBinning b;
    if (d.single_size()) {
        if (bins > 0) b.bins = bins;
        return b;
    }
    // Quantiles by bisection on the exact CDF of the truncated distribution.
    auto quantile = [&](double q) {
        double lo = std::max(0.0, d.r_min), hi = std::isfinite(d.r_max) ? d.r_max : 1.0;
        while (d.cdf(hi) < q) hi *= 2;
        for (int i = 0; i < 100; ++i) {
            const double mid = 0.5 * (lo + hi);
            (d.cdf(mid) < q ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    b.lo = std::floor(quantile(1e-3) * 10.0) / 10.0;
    b.hi = std::ceil(quantile(1 - 1e-3) * 10.0) / 10.0;
    b.bins = bins > 0 ? bins : std::max(1, int(std::lround((b.hi - b.lo) * 10.0)));
    return b;
}

FlaggedPolicy parse_flagged_policy(const std::string& s) {
    if (s == "exclude-volume") return FlaggedPolicy::exclude_volume;
    if (s == "exclude-all") return FlaggedPolicy::exclude_all;
    usage_error("--flagged: unknown value '" + s + "' (expected exclude-volume or exclude-all)");
}
std::string to_string(FlaggedPolicy p) { return p == FlaggedPolicy::exclude_volume ? "exclude-volume" : "exclude-all"; }

McStatistics::McStatistics(const ProfileBinning& b, FlaggedPolicy p)
    : phi_pdf(0.0, 1.0, 200), omega_pdf(0.0, 6.0, 300), v_c_pdf(-3.0, 5.0, 400, true),
      binning(b), policy(p), profile(std::size_t(b.bins)) {}

void McStatistics::add(const Cell* cells_in, std::size_t n) {
    // log10 V_c of the valid cells, vectorised (vmath::log_array, the same bits as log10_of)
    constexpr std::size_t slice = 256;
    constexpr double inv_ln10 = 0.43429448190325182765;
    double lg[slice];
    for (std::size_t start = 0; start < n; start += slice) {
        const std::size_t m = std::min(slice, n - start);
        for (std::size_t i = 0; i < m; ++i) lg[i] = cells_in[start + i].valid ? cells_in[start + i].v_c : 1.0;
        vmath::log_array(lg, lg, m);
        for (std::size_t i = 0; i < m; ++i) {
            const Cell& c = cells_in[start + i];
            const bool plain = c.v_c >= DBL_MIN && c.v_c <= DBL_MAX;
            add_one(c, plain ? lg[i] * inv_ln10 : BinnedHistogram::log10_of(c.v_c));
        }
    }
}

void McStatistics::add_one(const Cell& c, double log10_v_c) {
    ++cells;
    flagged += !c.valid;
    saturated += c.saturated;
    const int bin = binning.index(c.r_c);
    if (bin >= 0) { ++profile[std::size_t(bin)].count; profile[std::size_t(bin)].flagged += !c.valid; }
    if (!c.valid && policy == FlaggedPolicy::exclude_all) return;
    r_c.add(c.r_c);
    nb.add(c.n_b);
    z.add(c.z);
    omega_tot.add(c.omega_tot);
    nb_vs_r.add(c.r_c, c.n_b);
    nb_pdf.add(c.n_b);
    z_pdf.add(c.z);
    omega_pdf.add(c.omega_tot / std::numbers::pi);
    ProfileBin* p = bin >= 0 ? &profile[std::size_t(bin)] : nullptr;
    if (p) { p->z.add(c.z); p->nb.add(c.n_b); p->omega_tot.add(c.omega_tot); }
    if (!c.valid) return;
    phi.add(c.phi_local);
    v_c.add(c.v_c);
    phi_pdf.add(c.phi_local);
    v_c_pdf.add_on_axis(log10_v_c);
    sum_particle_volume += 4.0 / 3.0 * std::numbers::pi * c.r_c * c.r_c * c.r_c;
    sum_cell_volume += c.v_c;
    max_cell_volume = std::max(max_cell_volume, c.v_c);
    if (p) p->phi.add(c.phi_local);
}

void McStatistics::merge(const McStatistics& o) {
    cells += o.cells;
    flagged += o.flagged;
    saturated += o.saturated;
    r_c.merge(o.r_c); nb.merge(o.nb); z.merge(o.z); phi.merge(o.phi); omega_tot.merge(o.omega_tot); v_c.merge(o.v_c);
    sum_particle_volume += o.sum_particle_volume;
    sum_cell_volume += o.sum_cell_volume;
    max_cell_volume = std::max(max_cell_volume, o.max_cell_volume);
    nb_vs_r.merge(o.nb_vs_r);
    nb_pdf.merge(o.nb_pdf); z_pdf.merge(o.z_pdf);
    phi_pdf.merge(o.phi_pdf); omega_pdf.merge(o.omega_pdf); v_c_pdf.merge(o.v_c_pdf);
    for (std::size_t i = 0; i < profile.size(); ++i) {
        ProfileBin& p = profile[i];
        const ProfileBin& q = o.profile[i];
        p.count += q.count; p.flagged += q.flagged;
        p.phi.merge(q.phi); p.z.merge(q.z); p.nb.merge(q.nb); p.omega_tot.merge(q.omega_tot);
    }
}

void McStatistics::clear() {
    // Reset in place (no reallocation: clear() runs once per block).
    cells = flagged = saturated = 0;
    r_c = nb = z = phi = omega_tot = v_c = Moments{};
    sum_particle_volume = sum_cell_volume = max_cell_volume = 0;
    nb_vs_r = LinearFit{};
    std::fill(nb_pdf.counts.begin(), nb_pdf.counts.end(), 0);
    std::fill(z_pdf.counts.begin(), z_pdf.counts.end(), 0);
    for (BinnedHistogram* h : {&phi_pdf, &omega_pdf, &v_c_pdf}) {
        std::fill(h->counts.begin(), h->counts.end(), 0);
        h->underflow = h->overflow = 0;
    }
    std::fill(profile.begin(), profile.end(), ProfileBin{});
}

}  // namespace sizetopo::model
