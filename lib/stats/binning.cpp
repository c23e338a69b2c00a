// Equal-width and equal-count size bins with mean and standard error, and histograms with CDFs.
#include "stats/binning.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include "core/error.hpp"

namespace sizetopo::stats {

BinMode parse_bin_mode(const std::string& s) {
    if (s == "width") return BinMode::equal_width;
    if (s == "count") return BinMode::equal_count;
    usage_error("--bin-mode must be width or count, not '" + s + "'");
}

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void summarise(ProfileBin& bin, const std::vector<std::size_t>& members, const std::vector<std::vector<double>>& q) {
    bin.count = members.size();
    for (const auto& values : q) {
        double sum = 0;
        for (auto i : members) sum += values[i];
        const double mean = members.empty() ? nan : sum / members.size();
        double ss = 0;
        for (auto i : members) ss += (values[i] - mean) * (values[i] - mean);
        bin.mean.push_back(mean);
        bin.sem.push_back(members.size() < 2 ? nan : std::sqrt(ss / (members.size() - 1) / members.size()));
    }
}
}  // namespace

std::vector<ProfileBin> bin_profiles(const std::vector<double>& r, const std::vector<std::vector<double>>& quantities,
                                     int bins, BinMode mode) {
    if (bins < 1) usage_error("--bins must be >= 1");
    if (r.empty()) internal_error("bin_profiles: no values");
    std::vector<std::size_t> order(r.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return r[a] < r[b]; });
    const double lo = r[order.front()], hi = r[order.back()];
    std::vector<ProfileBin> out;
    if (mode == BinMode::equal_width) {
        const int n_bins = hi > lo ? bins : 1;  // a monodisperse packing has one size
        const double width = (hi - lo) / n_bins;
        std::vector<std::vector<std::size_t>> members(n_bins);
        for (auto i : order) {
            const int b = width > 0 ? std::min(n_bins - 1, int((r[i] - lo) / width)) : 0;
            members[b].push_back(i);
        }
        for (int b = 0; b < n_bins; ++b) {
            ProfileBin bin;
            bin.r_lo = lo + b * width;
            bin.r_hi = b == n_bins - 1 ? hi : lo + (b + 1) * width;
            bin.r_centre = 0.5 * (bin.r_lo + bin.r_hi);
            summarise(bin, members[b], quantities);
            out.push_back(std::move(bin));
        }
    } else {
        const std::size_t n = order.size(), n_bins = std::min<std::size_t>(bins, n);
        for (std::size_t b = 0; b < n_bins; ++b) {
            const std::size_t begin = b * n / n_bins, end = (b + 1) * n / n_bins;
            std::vector<std::size_t> members(order.begin() + begin, order.begin() + end);
            ProfileBin bin;
            bin.r_lo = r[members.front()];
            bin.r_hi = r[members.back()];
            double sum = 0;
            for (auto i : members) sum += r[i];
            bin.r_centre = sum / members.size();
            summarise(bin, members, quantities);
            out.push_back(std::move(bin));
        }
    }
    return out;
}

std::vector<DistributionBin> histogram(std::vector<double> values, int bins, bool integer) {
    if (values.empty()) internal_error("histogram: no values");
    if (bins < 1) usage_error("--pdf-bins must be >= 1");
    std::sort(values.begin(), values.end());
    const double lo = values.front(), hi = values.back();
    double start, width;
    int n_bins;
    if (integer) {
        start = std::round(lo) - 0.5;
        width = 1;
        n_bins = int(std::round(hi) - std::round(lo)) + 1;
    } else {
        n_bins = hi > lo ? bins : 1;
        start = lo;
        width = hi > lo ? (hi - lo) / n_bins : 1;
    }
    std::vector<DistributionBin> out(n_bins);
    for (double v : values) ++out[std::clamp(int((v - start) / width), 0, n_bins - 1)].count;
    const double n = double(values.size());
    std::size_t cumulative = 0;
    for (int b = 0; b < n_bins; ++b) {
        auto& bin = out[b];
        bin.lo = start + b * width;
        bin.hi = (!integer && b == n_bins - 1) ? hi : start + (b + 1) * width;
        bin.centre = integer ? std::round(lo) + b : 0.5 * (bin.lo + bin.hi);
        cumulative += bin.count;
        bin.pdf = bin.count / (n * width);
        bin.cdf = cumulative / n;
    }
    return out;
}

}  // namespace sizetopo::stats
