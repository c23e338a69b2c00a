// The two abscissae of the exponential laws in Ad: Ad itself and log10 Ad (the paper's semi-log axes).
#include <cmath>
#include "fit/exp_law.hpp"

namespace sizetopo::fit {
namespace {

class ExpInAd final : public LawForm {
public:
    std::string name() const override { return "exp_ad"; }
    std::string formula() const override { return "a + b*exp(c*Ad)"; }
    double abscissa(double ad) const override { return ad; }
};

class ExpInLog10Ad final : public LawForm {
public:
    std::string name() const override { return "exp_log10_ad"; }
    std::string formula() const override { return "a + b*exp(c*log10(Ad))"; }
    double abscissa(double ad) const override { return std::log10(ad); }
};

}  // namespace

const std::vector<std::unique_ptr<LawForm>>& law_forms() {
    static const std::vector<std::unique_ptr<LawForm>> forms = [] {
        std::vector<std::unique_ptr<LawForm>> v;
        v.push_back(std::make_unique<ExpInAd>());
        v.push_back(std::make_unique<ExpInLog10Ad>());
        return v;
    }();
    return forms;
}

}  // namespace sizetopo::fit
