// Normal slot: elastic normal laws (Hertz, JKR) with contact formation and rupture.
#pragma once
#include <cmath>

#include "dem/contact_model.hpp"
#include "dem/jkr.hpp"

namespace sizetopo::dem {

/// Hertz: a = √(Rδ), F_ne = (4/3)E* a³/R, in contact only while δ > 0 (Johnson 1985, §4.2).
struct NormalHertz {
    static constexpr const char* keyword = "hertz";
    static constexpr bool cohesive = false;
    static bool evaluate(const PairCoefficients& p, double overlap, ContactHistory& h, NormalState& s) {
        if (overlap <= 0.0) {
            if (h.touching) h = ContactHistory{};
            return false;
        }
        h.touching = true;
        s.overlap = overlap;
        s.radius_ratio = 0.0;
        s.contact_radius = std::sqrt(p.effective_radius * overlap);
        s.stiffness = 4.0 / 3.0 * p.effective_modulus * s.contact_radius;  // k_N (reference §1.5)
        s.elastic_force = s.stiffness * overlap;
        s.energy = 0.4 * s.elastic_force * overlap;  // ∫F dδ = (2/5) F δ
        return true;
    }
};

/// JKR with Marshall's contact logic (seed Eq. 1; reference §1.2–1.4): forms when δ ≥ 0 (snap-in
/// to −8/9 F_C), persists as a tensile neck while δ ≥ −rupture_overlap, then all histories reset.
struct NormalJKR {
    static constexpr const char* keyword = "jkr";
    static constexpr bool cohesive = true;
    static bool evaluate(const PairCoefficients& p, double overlap, ContactHistory& h, NormalState& s) {
        if (!h.touching) {
            if (overlap < 0.0) return false;
            h.touching = true;
        } else if (overlap < -p.rupture_overlap) {
            h = ContactHistory{};
            return false;
        }
        const double x = jkr::contact_radius_ratio(overlap / p.critical_overlap);
        s.overlap = overlap;
        s.radius_ratio = x;
        s.contact_radius = x * p.zero_load_radius;
        s.elastic_force = p.pulloff_force * jkr::force_ratio(x);
        s.stiffness = 4.0 / 3.0 * p.effective_modulus * s.contact_radius;  // k_N (reference §1.5)
        s.energy = p.pulloff_force * p.critical_overlap *
                   (jkr::energy_ratio(x) - jkr::energy_ratio(jkr::x_touch));
        return true;
    }
};

}  // namespace sizetopo::dem
