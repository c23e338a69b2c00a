// Uniform gap law on [0, MAX] (paper: d_s uniform on [0, r_p0] for Ad <= 0.48 and non-adhesive).
#include <algorithm>
#include <sstream>
#include "core/samplers.hpp"
#include "model/gap_law.hpp"

namespace sizetopo::model {
namespace {
class UniformGap final : public GapLaw {
public:
    explicit UniformGap(double max) : max_(max) {}
    double sample(Rng& rng) const override { return sample_uniform(rng, 0.0, max_); }
    double quantile(double u) const override { return max_ * u; }
    double cdf(double x) const override { return std::clamp(x / max_, 0.0, 1.0); }
    GapInlineForm inline_form() const override { return {GapInlineForm::uniform, max_}; }
    double mean() const override { return 0.5 * max_; }
    std::string spec() const override { std::ostringstream o; o.precision(17); o << "uniform:" << max_; return o.str(); }
private:
    double max_;
};
}  // namespace

std::unique_ptr<GapLaw> make_uniform_gap(const std::string& arg) {
    return std::make_unique<UniformGap>(parse_gap_parameter("uniform", arg));
}

}  // namespace sizetopo::model
