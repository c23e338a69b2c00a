// The registry of gap laws: one line per law; make_gap_law() dispatches on the spec's name.
#include <cmath>
#include "core/error.hpp"
#include "model/gap_law.hpp"

namespace sizetopo::model {

const std::vector<GapLawEntry>& gap_laws() {
    static const std::vector<GapLawEntry> laws = {
        {"rayleigh", "rayleigh:SCALE  Rayleigh with scale (mode) SCALE r_p0, mean SCALE*sqrt(pi/2)", make_rayleigh_gap},
        {"rayleigh-mean", "rayleigh-mean:MEAN  Rayleigh with mean MEAN r_p0 (scale MEAN/sqrt(pi/2))", make_rayleigh_mean_gap},
        {"uniform", "uniform:MAX  uniform on [0, MAX] r_p0", make_uniform_gap},
        {"hist", "hist:FILE  empirical d_s histogram (CSV from localstats; see docs/granocentric-mc.md)", make_histogram_gap},
    };
    return laws;
}

std::unique_ptr<GapLaw> make_gap_law(const std::string& spec) {
    const auto colon = spec.find(':');
    if (colon == std::string::npos || colon + 1 >= spec.size())
        usage_error("--gap: expected NAME:ARG (e.g. rayleigh:1.28, uniform:1, hist:FILE), got '" + spec + "'");
    const std::string name = spec.substr(0, colon), arg = spec.substr(colon + 1);
    std::string known;
    for (const auto& law : gap_laws()) {
        if (name == law.name) return law.make(arg);
        known += std::string(known.empty() ? "" : ", ") + law.name;
    }
    usage_error("--gap: unknown gap law '" + name + "' (known: " + known + ")");
}

double parse_gap_parameter(const std::string& law, const std::string& text) {
    std::size_t used = 0;
    double v = 0;
    try { v = std::stod(text, &used); } catch (const std::exception&) { used = 0; }
    if (used != text.size() || used == 0)
        usage_error("--gap " + law + ": expected a number, got '" + text + "'");
    if (!(v > 0.0) || !std::isfinite(v))
        usage_error("--gap " + law + ": the parameter must be a finite number > 0, got " + text);
    return v;
}

}  // namespace sizetopo::model
