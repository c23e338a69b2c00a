// ContactTable: the pair contacts carried across Verlet-list rebuilds (contact_table.hpp).
#include "deposit/contact_table.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "dem/parallel.hpp"

namespace sizetopo::deposit {

namespace {
bool pair_less(std::uint32_t i1, std::uint32_t j1, std::uint32_t i2, std::uint32_t j2) {
    return i1 < i2 || (i1 == i2 && j1 < j2);
}
}  // namespace

void ContactTable::rebuild(const std::vector<VerletList::Pair>& candidates, const dem::Particles& p,
                           const dem::ContactModel& model) {
    const auto& old_pairs = pairs_;
    const std::size_t n = p.size(), old_count = old_pairs.size();
    // Each thread takes the contacts whose i lies in its share of the particles: the candidates,
    // the old table's two runs (touching at the last rebuild, then the rest) and the new table's
    // two runs are all in (i, j) order, so every share is one contiguous piece of each, and the
    // new table, its runs and its per-particle lists come out the same for any thread count.
    const int threads = candidates.size() > 2 * dem::parallel_threshold ? omp_get_max_threads() : 1;
    struct Origin {
        std::uint32_t i, j;
        std::size_t old;  ///< index in the old table, or `fresh`
    };
    constexpr std::size_t fresh = std::numeric_limits<std::size_t>::max();
    std::vector<std::vector<Origin>> plans(threads);        // per share, in (i, j) order
    std::vector<std::size_t> touching_in(threads + 1, 0), far_in(threads + 1, 0), plan_in(threads + 1, 0);
    std::vector<std::vector<std::uint32_t>> j_counts(threads);  // per share: contacts per particle as j
    as_i_start_.assign(n + 1, 0);
    as_j_start_.assign(n + 1, 0);
    dem::PairTable& merged = previous_;
#pragma omp parallel num_threads(threads)
    {
        const int t = omp_get_thread_num();
        const std::uint32_t i_lo = std::uint32_t(n * t / threads), i_hi = std::uint32_t(n * (t + 1) / threads);
        // The first entry of a sorted range [begin, end) whose i is at least i0.
        auto first_of = [](std::size_t begin, std::size_t end, std::uint32_t i0, auto i_of) {
            while (begin < end) {
                const std::size_t mid = begin + (end - begin) / 2;
                if (i_of(mid) < i0) begin = mid + 1; else end = mid;
            }
            return begin;
        };
        auto old_i = [&](std::size_t c) { return old_pairs.i[c]; };
        auto cand_i = [&](std::size_t c) { return candidates[c].i; };
        std::size_t a = first_of(0, touching_end_, i_lo, old_i), a_end = first_of(0, touching_end_, i_hi, old_i);
        std::size_t b = first_of(touching_end_, old_count, i_lo, old_i),
                    b_end = first_of(touching_end_, old_count, i_hi, old_i);
        const std::size_t c_begin = first_of(0, candidates.size(), i_lo, cand_i),
                          c_end = first_of(0, candidates.size(), i_hi, cand_i);
        // This share of the old table in (i, j) order: one merge of its two runs.
        std::vector<std::uint32_t> old_sorted;
        old_sorted.reserve(a_end - a + b_end - b);
        while (a < a_end || b < b_end) {
            const bool take_a = b == b_end || (a < a_end && pair_less(old_pairs.i[a], old_pairs.j[a], old_pairs.i[b],
                                                                      old_pairs.j[b]));
            old_sorted.push_back(std::uint32_t(take_a ? a++ : b++));
        }
        // Merge the new candidates with the old contacts: histories are carried over; an old
        // touching contact missing from the new list (impossible while the skin exceeds the
        // rupture distance, kept as a guarantee) stays, so no contact is lost or doubled.
        auto& plan = plans[t];
        plan.reserve(c_end - c_begin + 16);
        std::size_t next = 0;
        auto keep = [&](std::size_t c) { plan.push_back({old_pairs.i[c], old_pairs.j[c], c}); };
        for (std::size_t k = c_begin; k < c_end; ++k) {
            const auto& c = candidates[k];
            while (next < old_sorted.size() &&
                   pair_less(old_pairs.i[old_sorted[next]], old_pairs.j[old_sorted[next]], c.i, c.j)) {
                if (old_pairs.touching[old_sorted[next]] != 0.0) keep(old_sorted[next]);
                ++next;
            }
            if (next < old_sorted.size() && old_pairs.i[old_sorted[next]] == c.i && old_pairs.j[old_sorted[next]] == c.j)
                keep(old_sorted[next++]);
            else
                plan.push_back({c.i, c.j, fresh});
        }
        for (; next < old_sorted.size(); ++next)
            if (old_pairs.touching[old_sorted[next]] != 0.0) keep(old_sorted[next]);
        auto bonded = [&](const Origin& o) { return o.old != fresh && old_pairs.touching[o.old] != 0.0; };
        std::size_t touching = 0;
        auto& j_count = j_counts[t];
        j_count.assign(n, 0);
        for (const auto& o : plan) {
            touching += bonded(o);
            ++as_i_start_[o.i + 1];  // i lies in this share
            ++j_count[o.j];
        }
        touching_in[t + 1] = touching;
        far_in[t + 1] = plan.size() - touching;
        plan_in[t + 1] = plan.size();
#pragma omp barrier
#pragma omp single
        {
            for (int s = 0; s < threads; ++s) {
                touching_in[s + 1] += touching_in[s];
                far_in[s + 1] += far_in[s];
                plan_in[s + 1] += plan_in[s];
            }
            touching_end_ = touching_in[threads];
            merged.resize(plan_in[threads]);
            as_j_contact_.assign(plan_in[threads], 0);
            as_i_contact_.assign(plan_in[threads], 0);
            // Per particle k, in partner order whatever the table order (so the force sums do not
            // depend on when the list was built): first the contacts where k is j (partners
            // i < k, ascending i), then those where k is i (partners j > k, ascending j).
            for (std::size_t k = 0; k < n; ++k) {
                as_i_start_[k + 1] += as_i_start_[k];
                std::uint32_t as_j = 0;
                for (const auto& counts : j_counts) as_j += counts[k];
                as_j_start_[k + 1] = as_j_start_[k] + as_j;
            }
        }  // implicit barrier
        // Where this share's contacts go: touching ones first, then the other candidates, each run
        // in (i, j) order. The step evaluates contacts in blocks of SIMD lanes and skips a block
        // with nobody in reach, so the far candidates (most of the list in a loose bed) cost a
        // distance each.
        std::vector<std::uint32_t> as_j_fill(n);  // next as_j_contact_ entry of each j for this share
        for (std::size_t k = 0; k < n; ++k) {
            std::uint32_t before = 0;
            for (int s = 0; s < t; ++s) before += j_counts[s][k];
            as_j_fill[k] = as_j_start_[k] + before;
        }
        std::size_t next_touching = touching_in[t], next_far = touching_end_ + far_in[t], e = plan_in[t];
        for (const auto& o : plan) {
            const std::uint32_t slot = std::uint32_t(bonded(o) ? next_touching++ : next_far++);
            if (o.old != fresh)
                merged.copy(slot, old_pairs, o.old);
            else
                merged.set(slot, o.i, o.j, model.pair(p.radius[o.i], p.mass[o.i], p.radius[o.j], p.mass[o.j]), {});
            as_i_contact_[e++] = slot;  // the plan is in (i, j) order
            as_j_contact_[as_j_fill[o.j]++] = slot;
        }
    }
    std::swap(pairs_, previous_);
}

void ContactTable::restore(std::vector<StoredContact> stored, const dem::Particles& p, const dem::ContactModel& model) {
    std::sort(stored.begin(), stored.end(),
              [](const StoredContact& a, const StoredContact& b) { return pair_less(a.i, a.j, b.i, b.j); });
    for (std::size_t c = 1; c < stored.size(); ++c)
        if (stored[c].i == stored[c - 1].i && stored[c].j == stored[c - 1].j)
            internal_error("restore_contacts: duplicate contact (" + std::to_string(stored[c].i) + ", " +
                           std::to_string(stored[c].j) + ")");
    pairs_.clear();
    for (const auto& s : stored)
        pairs_.push_back(s.i, s.j, model.pair(p.radius[s.i], p.mass[s.i], p.radius[s.j], p.mass[s.j]), s.history);
    touching_end_ = pairs_.size();  // one run, sorted (rebuild's precondition)
}

unsigned ContactTable::sum(std::size_t k, Vec3& force, Vec3& torque) const {
    // Scalar accumulators and the table's arrays as raw pointers held in registers: through
    // Eigen temporaries and the vectors' members, GCC spilled the sums and reloaded every array's
    // address at each contact (this pass was a fifth of a step).
    const auto& pairs = pairs_;
    const double *touching = pairs.touching.data(), *fx = pairs.force_x.data(), *fy = pairs.force_y.data(),
                 *fz = pairs.force_z.data();
    const std::uint32_t *as_j = as_j_contact_.data(), *as_i = as_i_contact_.data();
    double f0 = 0, f1 = 0, f2 = 0, t0 = 0, t1 = 0, t2 = 0;
    unsigned count = 0;
    {
        const double *tx = pairs.torque_j_x.data(), *ty = pairs.torque_j_y.data(), *tz = pairs.torque_j_z.data();
        for (std::uint32_t e = as_j_start_[k], end = as_j_start_[k + 1]; e < end; ++e) {
            const std::uint32_t c = as_j[e];
            if (touching[c] == 0.0) continue;  // out of reach: zero force (most candidates)
            ++count;
            f0 -= fx[c], f1 -= fy[c], f2 -= fz[c];
            t0 += tx[c], t1 += ty[c], t2 += tz[c];
        }
    }
    {
        const double *tx = pairs.torque_i_x.data(), *ty = pairs.torque_i_y.data(), *tz = pairs.torque_i_z.data();
        for (std::uint32_t e = as_i_start_[k], end = as_i_start_[k + 1]; e < end; ++e) {
            const std::uint32_t c = as_i[e];
            if (touching[c] == 0.0) continue;
            ++count;
            f0 += fx[c], f1 += fy[c], f2 += fz[c];
            t0 += tx[c], t1 += ty[c], t2 += tz[c];
        }
    }
    force = Vec3(f0, f1, f2);
    torque = Vec3(t0, t1, t2);
    return count;
}

std::vector<std::uint32_t> ContactTable::in_pair_order() const {
    // as_i_contact_ lists, particle by particle, the contacts where it is i in ascending j; it
    // covers the table from its first rebuild on (before that the table is empty).
    if (as_i_contact_.size() != pairs_.size()) {
        std::vector<std::uint32_t> all(pairs_.size());
        for (std::size_t c = 0; c < all.size(); ++c) all[c] = std::uint32_t(c);
        return all;
    }
    return as_i_contact_;
}

}  // namespace sizetopo::deposit
