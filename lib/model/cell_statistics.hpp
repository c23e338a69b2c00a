// Streaming statistics of Monte Carlo cells: moments, histograms (PDFs), size profiles and a
// linear fit of n_b(r), all mergeable so per-block accumulators combine in a fixed order.
// Memory is constant in the number of cells.
#pragma once
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>
#include "core/linear_fit.hpp"
#include "core/size_distribution.hpp"
#include "model/granocentric.hpp"

namespace sizetopo::model {

/// Count, mean and variance, streamed. Adding keeps sums of x - shift and its square (shift =
/// the first value, so no cancellation and no division in the hot loop); merging combines
/// (n, mean, M2) pairs with Chan, Golub & LeVeque (1979).
struct Moments {
    double n = 0, shift = 0, sum = 0, sum_sq = 0;
    void add(double x) {
        if (n == 0) shift = x;
        const double d = x - shift;
        n += 1;
        sum += d;
        sum_sq += d * d;
    }
    void merge(const Moments& o);
    double mean() const { return n > 0 ? shift + sum / n : 0.0; }
    /// Sum of squared deviations from the mean.
    double m2() const { return n > 0 ? std::max(0.0, sum_sq - sum * sum / n) : 0.0; }
    double variance() const { return n > 1 ? m2() / (n - 1) : 0.0; }  ///< sample variance
    double sd() const;
    double sem() const;  ///< standard error of the mean, sd / sqrt(n); 0 for n < 2
};

/// Histogram of a non-negative integer (n_b, Z); grows to the largest value seen.
struct CountHistogram {
    std::vector<std::uint64_t> counts;
    void add(int k) {
        if (std::size_t(k) >= counts.size()) counts.resize(std::size_t(k) + 1, 0);
        ++counts[std::size_t(k)];
    }
    void merge(const CountHistogram& o);
    std::uint64_t total() const;
};

/// Equal-width histogram on [lo, hi) of x (or of log10 x when `log10` is set), with under- and
/// overflow counts.
struct BinnedHistogram {
    double lo = 0, hi = 1;
    bool log10 = false;
    double scale = 0;  ///< bins per unit of x (or of log10 x): bins / (hi - lo)
    std::vector<std::uint64_t> counts;
    std::uint64_t underflow = 0, overflow = 0;
    BinnedHistogram() = default;
    BinnedHistogram(double lo_, double hi_, int bins, bool log10_ = false);
    void add(double x);
    /// add(x) given t = x, or the log10 x that add() computes (log10_of), on the binned axis.
    void add_on_axis(double t);
    /// The log10 add() uses: vmath::log(x) / ln 10 for positive normal x (std::log10 otherwise).
    static double log10_of(double x);
    void merge(const BinnedHistogram& o);
    /// Lower edge of bin i (in x, not log10 x); edge(bins) is the upper edge of the last bin.
    double edge(std::size_t i) const;
    std::uint64_t total() const;
};

/// Size bins in r / r_p0: `bins` equal-width bins on [lo, hi).
struct ProfileBinning {
    double lo = 0.95, hi = 1.05;
    int bins = 1;
    /// Bin of r, or -1 outside [lo, hi).
    int index(double r) const;
    double centre(int i) const { return lo + (i + 0.5) * (hi - lo) / bins; }
    /// Usage error unless lo < hi, both finite, lo >= 0 and 1 <= bins <= 100000.
    void validate() const;
};
/// Default bins: width 0.1 (as the paper's size profiles) covering the 0.1% and 99.9% quantiles of the
/// distribution, rounded outwards to multiples of 0.1; for `bins` > 0, that many equal bins on
/// the same range. Monodisperse: one bin [0.95, 1.05).
ProfileBinning default_binning(const SizeDistribution& d, int bins = 0);

/// Which cells enter which statistics (docs/model.md, open choice 11). A cell is "flagged" when a
/// cone passes the sheet's asymptote (Cell::valid false, V_c infinite); it is always counted.
enum class FlaggedPolicy {
    exclude_volume,  ///< default: flagged cells enter n_b, Z, Omega_tot, but not V_c and phi
    exclude_all      ///< flagged cells enter no statistic except the flagged count
};
FlaggedPolicy parse_flagged_policy(const std::string& s);
std::string to_string(FlaggedPolicy p);

/// One size bin of the profiles.
struct ProfileBin {
    std::uint64_t count = 0, flagged = 0;  ///< cells whose r falls in the bin; flagged among them
    Moments phi, z, nb, omega_tot;
};

/// Everything the tool reports, accumulated cell by cell.
struct McStatistics {
    McStatistics(const ProfileBinning& binning, FlaggedPolicy policy);

    std::uint64_t cells = 0, flagged = 0, saturated = 0;
    Moments r_c, nb, z, phi, omega_tot, v_c;
    double sum_particle_volume = 0, sum_cell_volume = 0;  ///< over cells in the volume statistics
    double max_cell_volume = 0;                           ///< the largest V_c among them
    LinearFit nb_vs_r;
    CountHistogram nb_pdf, z_pdf;
    BinnedHistogram phi_pdf;       ///< phi_local on [0, 1), 200 bins
    BinnedHistogram omega_pdf;     ///< Omega_tot / pi on [0, 6), 300 bins
    BinnedHistogram v_c_pdf;       ///< log10(V_c / r_p0^3) on [-3, 5), 400 bins
    ProfileBinning binning;
    FlaggedPolicy policy;
    std::vector<ProfileBin> profile;

private:
    void add_one(const Cell& c, double log10_v_c);
public:

    void add(const Cell& c) { add(&c, 1); }
    /// Adds n cells in order (the same as n add() calls; the log10 V_c of the batch vectorised).
    void add(const Cell* c, std::size_t n);
    /// Appends `o` (same binning and policy) as if its cells came after ours.
    void merge(const McStatistics& o);
    /// Forgets every cell (keeps binning and policy).
    void clear();
    /// phi_global = sum V_p / sum V_c (docs/model.md, open choice 13).
    double phi_global() const { return sum_cell_volume > 0 ? sum_particle_volume / sum_cell_volume : 0.0; }
    /// The largest cell's share of sum V_c. Near the sheet's asymptote Eq. 7's V_c grows as
    /// 1/den^2, a tail of infinite mean: where one cell holds a visible share, phi_global has not
    /// converged and depends on the seed (docs/model.md, "phi_global").
    double max_cell_share() const { return sum_cell_volume > 0 ? max_cell_volume / sum_cell_volume : 0.0; }
    double flagged_fraction() const { return cells ? double(flagged) / double(cells) : 0.0; }
};

}  // namespace sizetopo::model
