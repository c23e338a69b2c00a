// Registry of per-particle statistics, one row each, in output column order.
#include "stats/stat.hpp"

namespace sizetopo::stats {

const std::vector<std::unique_ptr<ParticleStatistic>>& particle_statistics() {
    static const std::vector<std::unique_ptr<ParticleStatistic>> stats = [] {
        std::vector<std::unique_ptr<ParticleStatistic>> v;
        v.push_back(make_stat_id());
        v.push_back(make_stat_r_over_r0());
        v.push_back(make_stat_phi_local());
        v.push_back(make_stat_z_local());
        v.push_back(make_stat_n_neighbours());
        v.push_back(make_stat_omega_tot());
        v.push_back(make_stat_z_geometric());
        v.push_back(make_stat_z_dem());
        v.push_back(make_stat_phi_cone());
        v.push_back(make_stat_phi_cone_faces());
        v.push_back(make_stat_phi_cone_occlusion());
        return v;
    }();
    return stats;
}

const ParticleStatistic* find_statistic(const std::string& name) {
    for (const auto& s : particle_statistics())
        if (s->name() == name) return s.get();
    return nullptr;
}

}  // namespace sizetopo::stats
