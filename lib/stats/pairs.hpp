// Per neighbour pair quantities (d_s / r_p0, solid angle, contact flags, face-area counting) and
// the contact criteria behind one interface: one file per criterion plus one registry row.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include "stats/cells.hpp"

namespace sizetopo::stats {

/// How pairs are judged.
struct PairOptions {
    std::string contact = "geometric";   ///< a registered ContactCriterion name
    double contact_tolerance = 1e-6;     ///< geometric contact when d_s < tolerance * r_p0
    double area_threshold = 0;           ///< a neighbour counts when its face area >= this fraction of the cell's total face area (0 = all)
};

/// One entry per CSR neighbour entry (directed pair i -> j).
struct PairTable {
    std::vector<double> ds_over_r0;
    std::vector<double> omega;                    ///< Eq. 4 with the pair's actual d_s, sr
    std::vector<std::uint8_t> in_contact;         ///< by the chosen criterion
    std::vector<std::uint8_t> contact_geometric;  ///< d_s < tolerance r_p0
    std::vector<std::uint8_t> contact_dem;        ///< in the DEM contact list (empty without one)
    std::vector<std::uint8_t> counted;            ///< passes the face-area threshold (contacts always count)
    std::size_t dem_contacts_not_neighbours = 0;  ///< DEM contacts whose pair shares no face (diagnostic)
};

/// Decides which neighbour pairs touch.
class ContactCriterion {
public:
    virtual ~ContactCriterion() = default;
    virtual std::string name() const = 0;
    virtual std::string description() const = 0;
    /// Whether the input carries what the criterion needs (the DEM list for "dem").
    virtual bool available(const CellComplex& cells) const = 0;
    /// Sets flags[k] for every CSR entry k; `unmatched` receives contacts that match no entry.
    virtual void mark(const CellComplex& cells, const PairOptions& options, std::vector<std::uint8_t>& flags,
                      std::size_t& unmatched) const = 0;
};

const std::vector<std::unique_ptr<ContactCriterion>>& contact_criteria();
/// The criterion called `name`; a usage error listing the known names otherwise.
const ContactCriterion& contact_criterion(const std::string& name);
std::unique_ptr<ContactCriterion> make_geometric_contact();
std::unique_ptr<ContactCriterion> make_dem_contact();

/// Builds the pair table. Throws a usage error when the chosen criterion is not available.
PairTable compute_pairs(const CellComplex& cells, const PairOptions& options);

}  // namespace sizetopo::stats
