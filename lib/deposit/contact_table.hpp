// The pair contacts of a deposition across Verlet-list rebuilds: the table of candidate pairs
// with their coefficients, histories and last results (dem::PairTable), carried from one list to
// the next, and each particle's contacts in partner order, so that force sums do not depend on
// when the list was built. System (system.hpp) evaluates and sums them; this class only keeps
// them.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/pair_table.hpp"
#include "dem/particles.hpp"
#include "deposit/neighbour_list.hpp"

namespace sizetopo::deposit {

/// A touching contact's history, as stored in checkpoints (everything else is recomputed).
struct StoredContact {
    std::uint32_t i, j;  ///< i < j; j == UINT32_MAX means the floor
    dem::ContactHistory history;
};

class ContactTable {
public:
    /// The table: two runs, each in (i, j) order: the contacts touching at the last rebuild
    /// [0, touching_end()), then the other candidates.
    dem::PairTable& pairs() { return pairs_; }
    const dem::PairTable& pairs() const { return pairs_; }
    std::size_t touching_end() const { return touching_end_; }
    /// Whether the per-particle lists cover n particles (false before the first rebuild).
    bool covers(std::size_t n) const { return as_i_start_.size() == n + 1; }

    /// The table of the list's candidate pairs (in (i, j) order): the contacts already in the
    /// table keep their history and last results, new ones get the model's coefficients and an
    /// empty history, and a touching contact missing from the candidates stays. The same table,
    /// runs and per-particle lists for any thread count.
    void rebuild(const std::vector<VerletList::Pair>& candidates, const dem::Particles& p,
                 const dem::ContactModel& model);
    /// A particle appended out of everybody's reach: no contacts, the lists stay valid.
    void add_isolated() {
        as_i_start_.push_back(as_i_start_.back());
        as_j_start_.push_back(as_j_start_.back());
    }
    /// The table made of these pair contacts alone (i < j; none twice, else an internal error), as
    /// one sorted run; the next rebuild() merges in the list's candidates.
    void restore(std::vector<StoredContact> pairs, const dem::Particles& p, const dem::ContactModel& model);

    /// f(c, partner) for each contact c of particle k: those where k is i (ascending j), then
    /// those where k is j (ascending i).
    template <class F> void for_each_contact(std::uint32_t k, F f) const {
        for (std::uint32_t e = as_i_start_[k]; e < as_i_start_[k + 1]; ++e) f(as_i_contact_[e], pairs_.j[as_i_contact_[e]]);
        for (std::uint32_t e = as_j_start_[k]; e < as_j_start_[k + 1]; ++e) f(as_j_contact_[e], pairs_.i[as_j_contact_[e]]);
    }
    /// The force and torque on particle k from its touching pair contacts (the last results, in
    /// partner order: partners i < k, then j > k) and their number.
    unsigned sum(std::size_t k, Vec3& force, Vec3& torque) const;
    /// Table indices of the pairs in (i, j) order, so outputs do not depend on the table's order.
    std::vector<std::uint32_t> in_pair_order() const;

private:
    dem::PairTable pairs_;
    // The table before the last rebuild, kept for its memory: the next rebuild writes into it,
    // so a fill (a rebuild every ~100 steps) does not map and fault in ~7 MB each time.
    dem::PairTable previous_;
    std::size_t touching_end_ = 0;
    // Per particle k: the contacts where k is j, as_j_contact_[as_j_start_[k] .. as_j_start_[k+1])
    // (ascending i), and those where k is i, as_i_contact_[as_i_start_[k] .. as_i_start_[k+1]).
    std::vector<std::uint32_t> as_j_start_, as_j_contact_, as_i_start_, as_i_contact_;
};

}  // namespace sizetopo::deposit
