// DEM contact: the pairs in packing.h5's /connectivity/contacts (which also holds JKR necks,
// stretched contacts with d_s > 0 that have not yet broken).
#include <algorithm>
#include <utility>
#include "stats/pairs.hpp"

namespace sizetopo::stats {
namespace {

class DemContact final : public ContactCriterion {
public:
    std::string name() const override { return "dem"; }
    std::string description() const override { return "pairs in the DEM contact list /connectivity/contacts"; }
    bool available(const CellComplex& cells) const override { return cells.has_dem_contacts; }
    void mark(const CellComplex& cells, const PairOptions&, std::vector<std::uint8_t>& flags,
              std::size_t& unmatched) const override {
        std::vector<std::pair<std::int64_t, std::int64_t>> contacts;
        contacts.reserve(cells.dem_contacts.size());
        for (const auto& c : cells.dem_contacts) contacts.emplace_back(std::min(c[0], c[1]), std::max(c[0], c[1]));
        std::sort(contacts.begin(), contacts.end());
        contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
        std::vector<std::uint8_t> matched(contacts.size(), 0);
        flags.assign(cells.neighbours.size(), 0);
        for (std::size_t i = 0; i < cells.size(); ++i)
            for (auto k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) {
                const std::int64_t j = cells.neighbours[k];
                const std::pair<std::int64_t, std::int64_t> key(std::min<std::int64_t>(i, j), std::max<std::int64_t>(i, j));
                const auto it = std::lower_bound(contacts.begin(), contacts.end(), key);
                if (it != contacts.end() && *it == key) {
                    flags[k] = 1;
                    matched[it - contacts.begin()] = 1;
                }
            }
        unmatched = std::count(matched.begin(), matched.end(), 0);
    }
};

}  // namespace

std::unique_ptr<ContactCriterion> make_dem_contact() { return std::make_unique<DemContact>(); }

}  // namespace sizetopo::stats
