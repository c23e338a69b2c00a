// Laws of the surface-to-surface gap d_s of non-contacting neighbours (paper step (iii)):
// Rayleigh, uniform, or an empirical histogram measured by `localstats`. Gaps are absolute, in
// units of r_p0 (docs/model.md, open choices 1 and 3).
#pragma once
#include <memory>
#include <string>
#include <vector>
#include "core/rng.hpp"

namespace sizetopo::model {

/// A law the Monte Carlo hot loop can draw inline, without a virtual call.
struct GapInlineForm {
    enum Kind { none, rayleigh, uniform } kind = none;
    double parameter = 0;  ///< Rayleigh scale or uniform upper bound
};

/// One gap law. New laws: one file defining a factory, plus one line in gap_registry.cpp.
class GapLaw {
public:
    virtual ~GapLaw() = default;
    /// One gap d_s / r_p0 >= 0.
    virtual double sample(Rng& rng) const = 0;
    /// The same law drawn with lib/core's samplers, for the reference loop (default: sample()).
    virtual double sample_reference(Rng& rng) const { return sample(rng); }
    /// Inverse CDF at u in [0, 1] (Q(0) the lowest gap, Q(1) the highest, possibly +inf): the
    /// fast path draws a non-contact's gap as Q(V), V uniform (see Granocentric::cells).
    virtual double quantile(double u) const = 0;
    /// Exact CDF of the law (for tests and checks).
    virtual double cdf(double d_s) const = 0;
    /// Mean of the law.
    virtual double mean() const = 0;
    /// The inline form, when the law has one (default: none, i.e. call sample()).
    virtual GapInlineForm inline_form() const { return {}; }
    /// The spec that recreates this law, e.g. "rayleigh:1.28".
    virtual std::string spec() const = 0;
};

/// A registered law: `name` in "name:ARG" specs, a help line, and the factory taking ARG.
struct GapLawEntry {
    const char* name;
    const char* help;
    std::unique_ptr<GapLaw> (*make)(const std::string& arg);
};
/// Every registered law, in the order --help lists them.
const std::vector<GapLawEntry>& gap_laws();

/// Parses "NAME:ARG" (e.g. "rayleigh:1.28", "uniform:1", "hist:ds_pdf.csv"); a bad spec is a
/// usage error, a bad histogram file a data or I/O error naming the file and column.
std::unique_ptr<GapLaw> make_gap_law(const std::string& spec);

/// Parses a strictly positive finite number for law `law` (usage error otherwise).
double parse_gap_parameter(const std::string& law, const std::string& text);

// Factories of the built-in laws (one file each).
std::unique_ptr<GapLaw> make_rayleigh_gap(const std::string& arg);
std::unique_ptr<GapLaw> make_rayleigh_mean_gap(const std::string& arg);
std::unique_ptr<GapLaw> make_uniform_gap(const std::string& arg);
std::unique_ptr<GapLaw> make_histogram_gap(const std::string& arg);

/// A piecewise-constant density on bins [edges[i], edges[i+1]) with non-negative `weights`
/// (counts or densities times widths), sampled by inverse CDF. `source` names the origin in
/// error messages. Throws data_error for unsorted edges, negative or all-zero weights.
std::unique_ptr<GapLaw> make_histogram_gap(std::vector<double> edges, std::vector<double> weights,
                                           const std::string& source);

}  // namespace sizetopo::model
