// Particle size distributions in units of the mean radius r_p0: mono, Gaussian, lognormal,
// uniform, bimodal (two Gaussian peaks) and a measured table of size classes, with optional
// truncation bounds. The formulas are derived in docs/size-distributions.md.
#pragma once
#include <limits>
#include <string>
#include <vector>
#include "core/rng.hpp"
#include "core/samplers.hpp"

namespace sizetopo {

enum class SizeKind { mono, gaussian, lognormal, uniform, bimodal, table };

/// Parses "mono" | "gaussian" | "lognormal" | "uniform" | "bimodal" | "table" (also "normal", "N",
/// "LN"); throws a usage error otherwise. A name only: bimodal's peaks and a table's classes are
/// set by set_bimodal() / set_classes() (or io::set_size_distribution for a whole --distribution).
SizeKind parse_size_kind(const std::string& name);
std::string to_string(SizeKind kind);
/// The paper's legend prefix: "N" for Gaussian, "LN" for lognormal, "mono"; "U", "BM", "T" for ours.
std::string legend_prefix(SizeKind kind);
/// The same for a distribution's name as files record it; an unknown name is returned as it is.
std::string legend_prefix(const std::string& name);

/// One size class of a table, in units of r_p0: radii in [lo, hi), number weight w (the weights
/// of a table sum to 1). Within a class, ln r is uniform (docs/size-distributions.md).
struct SizeClass { double lo = 0, hi = 0, w = 0; };

/// r / r_p0 drawn from `kind` with mean 1 and standard deviation `sigma` before truncation,
/// then truncated to the open window (r_min, r_max) by rejection.
///   gaussian:  r ~ N(1, sigma^2)                          [paper, Methodology]
///   lognormal: ln r ~ N(mu, s^2), s^2 = ln(1 + sigma^2), mu = -s^2/2   (moment-matched:
///              mean 1, sd sigma; docs/size-distributions.md)
///   uniform:   r ~ U(1 - sqrt(3) sigma, 1 + sqrt(3) sigma)   (mean 1, sd sigma)
///   bimodal:   a fraction f (by number) from N(m2, (sigma m2)^2), the rest from N(m1, (sigma m1)^2),
///              m2 = ratio m1, m1 = 1 / (1 - f + f ratio) (number mean 1); sigma is each peak's
///              relative width, not the whole distribution's (sigma = 0: a binary mixture)
///   table:     class k with probability w_k, ln r uniform within it; sigma is the table's
///              (set by set_classes), r_p0 the table's number-mean radius
/// Default window (0, inf): only non-positive radii are rejected, which shifts a Gaussian's mean
/// by +0.007 at sigma = 0.4 (docs/size-distributions.md).
struct SizeDistribution {
    SizeKind kind = SizeKind::mono;
    double sigma = 0.0;
    double r_min = 0.0;
    double r_max = std::numeric_limits<double>::infinity();
    double bimodal_ratio = 2.0;     ///< bimodal: mean radius of the large peak over the small one's
    double bimodal_fraction = 0.5;  ///< bimodal: number fraction of the large peak
    std::vector<SizeClass> classes; ///< table: in units of r_p0, weights summing to 1
    double table_r0 = 0.0;          ///< table: its number-mean radius, m
    std::string table_source, table_sha256;  ///< table: the file read and the SHA-256 of its bytes

    /// bimodal with these peaks (usage error for ratio <= 1 or a fraction outside (0, 1)).
    void set_bimodal(double ratio, double fraction);
    /// table from class edges (metres, increasing, edges[0] > 0: class k is [edges[k], edges[k+1]))
    /// and per-class percentages by volume (`by_volume`) or by number: number weights
    /// w_k = v_k / <r^3>_k when by volume, normalised; r_p0 = sum w_k <r>_k; sigma from <r^2>.
    /// Bad values are reported as bad data (data_error) of `where`.
    void set_classes(const std::vector<double>& edges, const std::vector<double>& percent, bool by_volume,
                     const std::string& where);
    /// Number-weighted mean of r^k within class c of a table, ln r uniform on [lo, hi):
    /// (hi^k - lo^k) / (k ln(hi / lo)) (docs/size-distributions.md).
    static double class_moment(const SizeClass& c, int k);
    /// True when every draw is the same radius (mono, or Gaussian / lognormal / uniform with sigma 0).
    bool single_size() const;

    /// Throws a usage error for sigma < 0, r_min >= r_max, r_min < 0, a window that rejects
    /// more than half of the draws, or sigma > 0 with kind mono.
    void validate() const;
    /// CDF of the truncated distribution at x (x in units of r_p0).
    double cdf(double x) const;
    /// Probability that an untruncated draw lands inside the window.
    double acceptance() const;
    /// The normal behind the distribution, before truncation: r ~ N(mu, s^2) (Gaussian; mono:
    /// s = 0) or ln r ~ N(mu, s^2) (lognormal, moment-matched: s^2 = ln(1 + sigma^2), mu = -s^2/2).
    void underlying_normal(double& mu, double& s) const;
    /// One-line description, e.g. "lognormal sigma=0.4 window=(0,inf)".
    std::string describe() const;
    /// The distribution's own parameters beyond kind, sigma and window as one line that
    /// set_extra() reads back: "" (mono, gaussian, lognormal, uniform), "ratio=2,fraction=0.3"
    /// (bimodal), "lo:hi:w;..." in units of r_p0 (table).
    std::string extra() const;
    /// Reads extra() back (a bad-data error naming `where` when it does not parse).
    void set_extra(const std::string& text, const std::string& where);
};

/// Draws r / r_p0 from a SizeDistribution. One sampler per random stream (it caches a normal variate).
class SizeSampler {
public:
    explicit SizeSampler(const SizeDistribution& d);
    double operator()(Rng& rng);
private:
    SizeDistribution d_;
    double mu_ = 0.0, s_ = 0.0;  // parameters of the underlying normal (of r or of ln r)
    TruncatedNormalSampler normal_;
    NormalSampler standard_;     // bimodal peaks
    std::vector<double> cumulative_;  // table: cumulative class weights
};

}  // namespace sizetopo
