// Per-particle statistics as small modules behind one interface: one file per statistic
// (stat_<name>.cpp) plus one row in stat_registry.cpp.
#pragma once
#include <memory>
#include <string>
#include <vector>
#include "stats/cells.hpp"
#include "stats/pairs.hpp"

namespace sizetopo::stats {

/// What a statistic may read.
struct StatsContext {
    const CellComplex& cells;
    const PairTable& pairs;
};

class ParticleStatistic {
public:
    virtual ~ParticleStatistic() = default;
    /// Column name in local.h5 (/particles/NAME) and the particles CSV.
    virtual std::string name() const = 0;
    virtual std::string description() const = 0;
    /// Unit attribute ("" for dimensionless).
    virtual std::string unit() const { return ""; }
    /// Prefix of the profile columns (KEY_mean, KEY_sem), or "" when not profiled.
    virtual std::string profile_key() const { return ""; }
    /// Integer-valued (PDF over integers).
    virtual bool integer() const { return false; }
    /// Whether the input has what it needs.
    virtual bool available(const StatsContext&) const { return true; }
    /// One value per particle (every particle, included or not; NaN where undefined, e.g. the
    /// local packing fraction of an unbounded cell).
    virtual std::vector<double> compute(const StatsContext& ctx) const = 0;
};

const std::vector<std::unique_ptr<ParticleStatistic>>& particle_statistics();
/// The statistic called `name`, or nullptr.
const ParticleStatistic* find_statistic(const std::string& name);

std::unique_ptr<ParticleStatistic> make_stat_id();
std::unique_ptr<ParticleStatistic> make_stat_r_over_r0();
std::unique_ptr<ParticleStatistic> make_stat_phi_local();
std::unique_ptr<ParticleStatistic> make_stat_z_local();
std::unique_ptr<ParticleStatistic> make_stat_n_neighbours();
std::unique_ptr<ParticleStatistic> make_stat_omega_tot();
std::unique_ptr<ParticleStatistic> make_stat_z_geometric();
std::unique_ptr<ParticleStatistic> make_stat_z_dem();
std::unique_ptr<ParticleStatistic> make_stat_phi_cone();
std::unique_ptr<ParticleStatistic> make_stat_phi_cone_faces();
std::unique_ptr<ParticleStatistic> make_stat_phi_cone_occlusion();

/// Sum over each particle's CSR entries of value(k) where keep(k).
template <class Value, class Keep>
std::vector<double> sum_over_neighbours(const CellComplex& cells, Value value, Keep keep) {
    std::vector<double> out(cells.size(), 0.0);
    for (std::size_t i = 0; i < cells.size(); ++i)
        for (auto k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k)
            if (keep(k)) out[i] += value(k);
    return out;
}

}  // namespace sizetopo::stats
