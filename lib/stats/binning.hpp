// Size profiles (means and standard errors in bins of r = r_p / r_p0, paper Figs. 2, 3) and
// PDFs/CDFs (Figs. 5a, 6, 7) of per-particle or per-pair values.
#pragma once
#include <string>
#include <vector>

namespace sizetopo::stats {

enum class BinMode { equal_width, equal_count };
BinMode parse_bin_mode(const std::string& s);

struct ProfileBin {
    double r_lo = 0, r_hi = 0;  ///< bin edges in r (equal count: the smallest and largest member)
    double r_centre = 0;        ///< equal width: (lo + hi)/2; equal count: mean r of the members
    std::size_t count = 0;
    std::vector<double> mean;   ///< per quantity
    std::vector<double> sem;    ///< sample sd / sqrt(count); NaN when count < 2
};

/// Bins `r` into `bins` bins (equal width over [min r, max r], or equal count after sorting by r)
/// and averages each of `quantities` (same length as r) per bin. Empty equal-width bins are kept
/// with count 0 and NaN means. Values that are NaN are a usage/internal error upstream (the
/// caller passes bulk particles only, which have finite values).
std::vector<ProfileBin> bin_profiles(const std::vector<double>& r, const std::vector<std::vector<double>>& quantities,
                                     int bins, BinMode mode);

struct DistributionBin {
    double lo = 0, hi = 0, centre = 0;
    std::size_t count = 0;
    double pdf = 0;  ///< count / (n * width): a density (integers: width 1, so a probability)
    double cdf = 0;  ///< fraction of values <= hi
};

/// Histogram of `values`: `bins` equal bins over [min, max], or, for integer data, one bin per
/// integer from min to max. Needs at least one value.
std::vector<DistributionBin> histogram(std::vector<double> values, int bins, bool integer);

}  // namespace sizetopo::stats
