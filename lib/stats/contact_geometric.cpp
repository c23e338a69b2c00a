// Geometric contact, the paper's rule: two neighbours touch when d < r_i + r_j, i.e. d_s < 0,
// relaxed by a tolerance (in r_p0) that absorbs rounding of stored positions.
#include "stats/pairs.hpp"

namespace sizetopo::stats {
namespace {

class GeometricContact final : public ContactCriterion {
public:
    std::string name() const override { return "geometric"; }
    std::string description() const override { return "d_s < tolerance * r_p0 (paper: d < r_i + r_j)"; }
    bool available(const CellComplex&) const override { return true; }
    void mark(const CellComplex& cells, const PairOptions& options, std::vector<std::uint8_t>& flags,
              std::size_t& unmatched) const override {
        const double limit = options.contact_tolerance * cells.r0;
        flags.assign(cells.gap.size(), 0);
        for (std::size_t k = 0; k < cells.gap.size(); ++k) flags[k] = cells.gap[k] < limit;
        unmatched = 0;
    }
};

}  // namespace

std::unique_ptr<ContactCriterion> make_geometric_contact() { return std::make_unique<GeometricContact>(); }

}  // namespace sizetopo::stats
