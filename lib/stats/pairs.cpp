// Pair table: d_s / r_p0, Eq. 4 solid angles, both contact readings, face-area counting; and the
// registry of contact criteria (one row each).
#include "stats/pairs.hpp"
#include "core/error.hpp"
#include "core/solid_angle.hpp"

namespace sizetopo::stats {

const std::vector<std::unique_ptr<ContactCriterion>>& contact_criteria() {
    static const std::vector<std::unique_ptr<ContactCriterion>> criteria = [] {
        std::vector<std::unique_ptr<ContactCriterion>> v;
        v.push_back(make_geometric_contact());
        v.push_back(make_dem_contact());
        return v;
    }();
    return criteria;
}

const ContactCriterion& contact_criterion(const std::string& name) {
    std::string known;
    for (const auto& c : contact_criteria()) {
        if (c->name() == name) return *c;
        known += (known.empty() ? "" : ", ") + c->name();
    }
    usage_error("--contact: unknown criterion '" + name + "' (known: " + known + ")");
}

PairTable compute_pairs(const CellComplex& cells, const PairOptions& options) {
    const ContactCriterion& chosen = contact_criterion(options.contact);
    if (!chosen.available(cells))
        usage_error("--contact " + chosen.name() + ": the packing has no DEM contact list (/connectivity/contacts)");
    if (!(options.contact_tolerance >= 0)) usage_error("--contact-tolerance must be >= 0");
    if (!(options.area_threshold >= 0 && options.area_threshold < 1)) usage_error("--area-threshold must lie in [0, 1)");

    const std::size_t k_total = cells.neighbours.size();
    PairTable t;
    t.ds_over_r0.resize(k_total);
    t.omega.resize(k_total);
    std::size_t unmatched = 0;
    contact_criterion("geometric").mark(cells, options, t.contact_geometric, unmatched);
    if (cells.has_dem_contacts) contact_criterion("dem").mark(cells, options, t.contact_dem, t.dem_contacts_not_neighbours);
    chosen.mark(cells, options, t.in_contact, unmatched);

    t.counted.assign(k_total, 1);
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto begin = cells.offsets[i], end = cells.offsets[i + 1];
        double total_area = 0;
        for (auto k = begin; k < end; ++k) total_area += cells.face_area[k];
        for (auto k = begin; k < end; ++k) {
            const std::size_t j = std::size_t(cells.neighbours[k]);
            t.ds_over_r0[k] = cells.gap[k] / cells.r0;
            t.omega[k] = solid_angle(cells.radius[i], cells.radius[j], cells.gap[k]);
            if (options.area_threshold > 0 && cells.face_area[k] < options.area_threshold * total_area && !t.in_contact[k])
                t.counted[k] = 0;
        }
    }
    return t;
}

}  // namespace sizetopo::stats
