// Size distributions: parsing, validation, exact CDFs, sampling.
#include "core/size_distribution.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <sstream>
#include "core/error.hpp"

namespace sizetopo {

SizeKind parse_size_kind(const std::string& name) {
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
    if (n == "mono" || n == "monodisperse") return SizeKind::mono;
    if (n == "gaussian" || n == "normal" || n == "n") return SizeKind::gaussian;
    if (n == "lognormal" || n == "ln") return SizeKind::lognormal;
    if (n == "uniform" || n == "u") return SizeKind::uniform;
    if (n == "bimodal" || n == "bm") return SizeKind::bimodal;
    if (n == "table" || n == "t") return SizeKind::table;
    usage_error("unknown size distribution '" + name + "' (expected mono, gaussian, lognormal, uniform, bimodal or table:FILE)");
}

std::string to_string(SizeKind kind) {
    switch (kind) {
        case SizeKind::mono: return "mono";
        case SizeKind::gaussian: return "gaussian";
        case SizeKind::lognormal: return "lognormal";
        case SizeKind::uniform: return "uniform";
        case SizeKind::bimodal: return "bimodal";
        case SizeKind::table: return "table";
    }
    return "?";
}

std::string legend_prefix(SizeKind kind) {
    switch (kind) {
        case SizeKind::mono: return "mono";
        case SizeKind::gaussian: return "N";
        case SizeKind::lognormal: return "LN";
        case SizeKind::uniform: return "U";
        case SizeKind::bimodal: return "BM";
        case SizeKind::table: return "T";
    }
    return "?";
}

std::string legend_prefix(const std::string& name) {
    try {
        return legend_prefix(parse_size_kind(name));
    } catch (const Error&) {
        return name;
    }
}

bool SizeDistribution::single_size() const {
    return kind == SizeKind::mono || (sigma == 0.0 && (kind == SizeKind::gaussian || kind == SizeKind::lognormal || kind == SizeKind::uniform));
}

void SizeDistribution::set_bimodal(double ratio, double fraction) {
    if (!(ratio > 1.0) || !std::isfinite(ratio)) usage_error("bimodal: the size ratio of the peaks must be > 1, got " + std::to_string(ratio));
    if (!(fraction > 0.0 && fraction < 1.0)) usage_error("bimodal: the number fraction of the large peak must be in (0, 1), got " + std::to_string(fraction));
    kind = SizeKind::bimodal;
    bimodal_ratio = ratio;
    bimodal_fraction = fraction;
}

double SizeDistribution::class_moment(const SizeClass& c, int k) {
    // ln r uniform on [lo, hi): density 1 / (r ln(hi/lo)); <r^k> = (hi^k - lo^k) / (k ln(hi/lo)).
    const double l = std::log(c.hi / c.lo);
    return (std::pow(c.hi, k) - std::pow(c.lo, k)) / (k * l);
}

void SizeDistribution::set_classes(const std::vector<double>& edges, const std::vector<double>& percent, bool by_volume,
                                   const std::string& where) {
    if (edges.size() < 2 || percent.size() + 1 != edges.size())
        data_error(where, "a size table needs at least two class edges and one percentage per class");
    if (!(edges[0] > 0.0)) data_error(where, "the lowest class edge must be > 0 (ln r is uniform within a class)");
    std::vector<SizeClass> c;
    double total = 0;
    for (size_t k = 0; k + 1 < edges.size(); ++k) {
        if (!(edges[k + 1] > edges[k]) || !std::isfinite(edges[k + 1]))
            data_error(where, "class edges must increase (row " + std::to_string(k + 2) + ")");
        if (!(percent[k] >= 0.0) || !std::isfinite(percent[k]))
            data_error(where, "percentages must be finite and >= 0 (row " + std::to_string(k + 2) + ")");
        SizeClass s{edges[k], edges[k + 1], percent[k]};
        if (by_volume) s.w = percent[k] / class_moment(s, 3);  // number weight = volume weight / <r^3>
        c.push_back(s);
        total += s.w;
    }
    if (!(total > 0.0)) data_error(where, "every class is empty (all percentages are 0)");
    double mean = 0, second = 0;
    for (auto& s : c) { s.w /= total; mean += s.w * class_moment(s, 1); second += s.w * class_moment(s, 2); }
    for (auto& s : c) { s.lo /= mean; s.hi /= mean; }
    kind = SizeKind::table;
    classes = std::move(c);
    table_r0 = mean;
    sigma = std::sqrt(std::max(0.0, second / (mean * mean) - 1.0));
}

std::string SizeDistribution::extra() const {
    std::ostringstream o;
    o.precision(17);
    if (kind == SizeKind::bimodal) o << "ratio=" << bimodal_ratio << ",fraction=" << bimodal_fraction;
    if (kind == SizeKind::table)
        for (size_t k = 0; k < classes.size(); ++k) o << (k ? ";" : "") << classes[k].lo << ":" << classes[k].hi << ":" << classes[k].w;
    return o.str();
}

void SizeDistribution::set_extra(const std::string& text, const std::string& where) {
    if (kind == SizeKind::bimodal) {
        double ratio = 0, fraction = 0;
        if (std::sscanf(text.c_str(), "ratio=%lf,fraction=%lf", &ratio, &fraction) != 2)
            data_error(where, "bimodal parameters: expected 'ratio=R,fraction=F', got '" + text + "'");
        set_bimodal(ratio, fraction);
    } else if (kind == SizeKind::table) {
        classes.clear();
        std::istringstream in(text);
        std::string item;
        while (std::getline(in, item, ';')) {
            SizeClass c;
            if (std::sscanf(item.c_str(), "%lf:%lf:%lf", &c.lo, &c.hi, &c.w) != 3 || !(c.lo > 0 && c.hi > c.lo && c.w >= 0))
                data_error(where, "size classes: expected 'lo:hi:w;...', got '" + item + "'");
            classes.push_back(c);
        }
    }
}

void SizeDistribution::underlying_normal(double& mu, double& s) const {
    if (kind == SizeKind::lognormal) {
        s = std::sqrt(std::log1p(sigma * sigma));
        mu = -0.5 * s * s;
    } else {
        mu = 1.0;
        s = kind == SizeKind::mono ? 0.0 : sigma;
    }
}

namespace {
// Maps a radius window onto the underlying normal's axis.
double to_axis(const SizeDistribution& d, double x) {
    if (d.kind != SizeKind::lognormal) return x;
    if (x <= 0.0) return -std::numeric_limits<double>::infinity();
    return std::log(x);
}
double step_or_normal(double x, double mu, double s) { return s == 0.0 ? (x >= mu ? 1.0 : 0.0) : normal_cdf((x - mu) / s); }
// The bimodal peaks' means: m1 = 1 / (1 - f + f ratio), m2 = ratio m1 (number mean 1).
double small_peak(const SizeDistribution& d) { return 1.0 / (1.0 - d.bimodal_fraction + d.bimodal_fraction * d.bimodal_ratio); }
double untruncated_cdf(const SizeDistribution& d, double x) {
    switch (d.kind) {
        case SizeKind::uniform: {
            const double h = std::sqrt(3.0) * d.sigma;
            if (h == 0.0) return x >= 1.0 ? 1.0 : 0.0;
            return std::clamp((x - (1.0 - h)) / (2.0 * h), 0.0, 1.0);
        }
        case SizeKind::bimodal: {
            const double m1 = small_peak(d), m2 = d.bimodal_ratio * m1, f = d.bimodal_fraction;
            return (1.0 - f) * step_or_normal(x, m1, d.sigma * m1) + f * step_or_normal(x, m2, d.sigma * m2);
        }
        case SizeKind::table: {
            double p = 0;
            for (const auto& c : d.classes) {
                if (x >= c.hi) p += c.w;
                else if (x > c.lo) p += c.w * std::log(x / c.lo) / std::log(c.hi / c.lo);
            }
            return std::min(p, 1.0);
        }
        default: {
            double mu, s;
            d.underlying_normal(mu, s);
            return step_or_normal(to_axis(d, x), mu, s);
        }
    }
}
}  // namespace

double SizeDistribution::acceptance() const {
    if (single_size()) return (1.0 > r_min && 1.0 < r_max) ? 1.0 : 0.0;
    return untruncated_cdf(*this, r_max) - untruncated_cdf(*this, r_min);
}

double SizeDistribution::cdf(double x) const {
    if (x <= r_min) return 0.0;
    if (x >= r_max) return 1.0;
    const double lo = untruncated_cdf(*this, r_min);
    const double hi = untruncated_cdf(*this, r_max);
    if (hi <= lo) return x >= 1.0 ? 1.0 : 0.0;
    return std::clamp((untruncated_cdf(*this, x) - lo) / (hi - lo), 0.0, 1.0);
}

void SizeDistribution::validate() const {
    if (!(sigma >= 0.0) || !std::isfinite(sigma))
        usage_error("size distribution: sigma must be a finite number >= 0, got " + std::to_string(sigma));
    if (kind == SizeKind::mono && sigma != 0.0)
        usage_error("size distribution: mono takes sigma = 0, got " + std::to_string(sigma));
    if (kind == SizeKind::table && classes.empty())
        usage_error("size distribution: a table needs its classes (--distribution table:FILE)");
    if (kind == SizeKind::bimodal) SizeDistribution().set_bimodal(bimodal_ratio, bimodal_fraction);
    if (!(r_min >= 0.0) || !(r_max > r_min))
        usage_error("size distribution: truncation window must satisfy 0 <= r_min < r_max, got (" +
                    std::to_string(r_min) + ", " + std::to_string(r_max) + ")");
    const double p = acceptance();
    if (p < 0.5)
        usage_error("size distribution: " + describe() + " keeps only " + std::to_string(p) +
                    " of the draws; widen the truncation window or lower sigma");
}

std::string SizeDistribution::describe() const {
    std::ostringstream o;
    o << to_string(kind) << " sigma=" << sigma;
    if (kind == SizeKind::bimodal) o << " ratio=" << bimodal_ratio << " fraction=" << bimodal_fraction;
    if (kind == SizeKind::table) o << " classes=" << classes.size() << " r0=" << table_r0 << "m";
    o << " window=(" << r_min << "," << r_max << ")";
    return o.str();
}

SizeSampler::SizeSampler(const SizeDistribution& d) : d_(d), normal_(0, 0, 0, 0) {
    d_.validate();
    if (d_.kind == SizeKind::gaussian || d_.kind == SizeKind::lognormal || d_.kind == SizeKind::mono) {
        d_.underlying_normal(mu_, s_);
        normal_ = TruncatedNormalSampler(mu_, s_, to_axis(d_, d_.r_min), to_axis(d_, d_.r_max));
    }
    double sum = 0;
    for (const auto& c : d_.classes) cumulative_.push_back(sum += c.w);
}

double SizeSampler::operator()(Rng& rng) {
    if (d_.single_size()) return 1.0;
    switch (d_.kind) {
        case SizeKind::uniform: {  // the support intersected with the window, uniformly (exact truncation)
            const double h = std::sqrt(3.0) * d_.sigma;
            return sample_uniform(rng, std::max(1.0 - h, d_.r_min), std::min(1.0 + h, d_.r_max));
        }
        case SizeKind::bimodal:
        case SizeKind::table:
            for (int tries = 0; tries < 100000; ++tries) {  // validate() made sure at least half is kept
                double r;
                if (d_.kind == SizeKind::bimodal) {
                    const double m1 = small_peak(d_);
                    const double m = rng.uniform() < d_.bimodal_fraction ? d_.bimodal_ratio * m1 : m1;
                    r = m + d_.sigma * m * standard_(rng);
                } else {
                    const double u = rng.uniform() * cumulative_.back();
                    const size_t k = std::min(size_t(std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin()),
                                              d_.classes.size() - 1);
                    const SizeClass& c = d_.classes[k];
                    r = c.lo * std::pow(c.hi / c.lo, rng.uniform());
                }
                if (r > d_.r_min && r < d_.r_max) return r;
            }
            throw std::runtime_error("SizeSampler: rejection did not end (" + d_.describe() + ")");
        default: {
            const double t = normal_(rng);
            return d_.kind == SizeKind::lognormal ? std::exp(t) : t;
        }
    }
}

}  // namespace sizetopo
