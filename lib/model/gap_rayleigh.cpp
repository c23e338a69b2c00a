// Rayleigh gap law (paper step (iii); Ad = 12 uses scale 1.28): pdf x/s^2 exp(-x^2/(2 s^2)).
#include <cmath>
#include <numbers>
#include <sstream>
#include "core/samplers.hpp"
#include "model/gap_law.hpp"
#include "core/ziggurat.hpp"

namespace sizetopo::model {
namespace {
class RayleighGap final : public GapLaw {
public:
    explicit RayleighGap(double scale) : scale_(scale) {}
    double sample(Rng& rng) const override { return sample_rayleigh_zig(rng, scale_); }
    double sample_reference(Rng& rng) const override { return sample_rayleigh(rng, scale_); }
    double quantile(double u) const override { return scale_ * std::sqrt(-2.0 * std::log1p(-u)); }
    double cdf(double x) const override { return x <= 0 ? 0.0 : -std::expm1(-x * x / (2 * scale_ * scale_)); }
    GapInlineForm inline_form() const override { return {GapInlineForm::rayleigh, scale_}; }
    double mean() const override { return scale_ * std::sqrt(std::numbers::pi / 2); }
    std::string spec() const override { std::ostringstream o; o.precision(17); o << "rayleigh:" << scale_; return o.str(); }
private:
    double scale_;
};
}  // namespace

/// "rayleigh:SCALE": SCALE is the scale (= mode) as in numpy's rayleigh(scale) (docs/model.md, open choice 2).
std::unique_ptr<GapLaw> make_rayleigh_gap(const std::string& arg) {
    return std::make_unique<RayleighGap>(parse_gap_parameter("rayleigh", arg));
}
/// "rayleigh-mean:MEAN": the other reading of "scale 1.28" (the mean), for sensitivity studies.
std::unique_ptr<GapLaw> make_rayleigh_mean_gap(const std::string& arg) {
    return std::make_unique<RayleighGap>(parse_gap_parameter("rayleigh-mean", arg) / std::sqrt(std::numbers::pi / 2));
}

}  // namespace sizetopo::model
