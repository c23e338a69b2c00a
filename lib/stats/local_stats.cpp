// The localstats pipeline on in-memory cells: pairs -> bulk -> statistic modules -> summaries.
#include "stats/local_stats.hpp"
#include <cmath>
#include <limits>
#include "core/error.hpp"

namespace sizetopo::stats {

std::vector<double> LocalStats::bulk_values(const std::string& name) const {
    const auto it = values.find(name);
    if (it == values.end()) internal_error("bulk_values: no statistic " + name);
    std::vector<double> out;
    for (std::size_t i = 0; i < bulk.included.size(); ++i)
        if (bulk.included[i]) out.push_back(it->second[i]);
    return out;
}

LocalStats compute_local_stats(const CellComplex& cells, const LocalStatsOptions& options, const std::string& where) {
    LocalStats s;
    s.pairs = compute_pairs(cells, options.pairs);
    s.bulk = select_bulk(cells, options.bulk);
    if (s.bulk.n_included == 0)
        data_error(where, "no bulk particles left (" + std::to_string(cells.size()) + " particles: " +
                              std::to_string(s.bulk.excluded_status) + " non-interior cells, " +
                              std::to_string(s.bulk.excluded_floor) + " within the margin of the floor, " +
                              std::to_string(s.bulk.excluded_top) + " within the margin of the top surface); lower --margin");
    const StatsContext ctx{cells, s.pairs};
    for (const auto& stat : particle_statistics()) {
        if (!stat->available(ctx)) continue;
        s.statistics.push_back(stat.get());
        s.values[stat->name()] = stat->compute(ctx);
    }

    const double nan = std::numeric_limits<double>::quiet_NaN();
    double v_particles = 0, v_cells = 0, z = 0, zg = 0, zd = 0, nb = 0, omega = 0, phi = 0;
    constexpr double four_thirds_pi = 4.18879020478639098462;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (!s.bulk.included[i]) continue;
        const double r = cells.radius[i];
        v_particles += four_thirds_pi * r * r * r;
        v_cells += cells.cell_volume[i];
        z += s.values["z_local"][i];
        zg += s.values["z_geometric"][i];
        if (cells.has_dem_contacts) zd += s.values["z_dem"][i];
        nb += s.values["n_neighbours"][i];
        omega += s.values["omega_tot"][i];
        phi += s.values["phi_local"][i];
        for (auto k = cells.offsets[i]; k < cells.offsets[i + 1]; ++k) {
            const auto j = std::size_t(cells.neighbours[k]);
            const bool first_side = !s.bulk.included[j] || i < j;  // each pair once
            if (first_side && s.pairs.counted[k] && !s.pairs.in_contact[k] && s.pairs.ds_over_r0[k] > 0)
                s.bulk_gaps.push_back(s.pairs.ds_over_r0[k]);
        }
    }
    const double n = double(s.bulk.n_included);
    s.global_phi = v_particles / v_cells;
    s.mean_z = z / n;
    s.mean_z_geometric = zg / n;
    s.mean_z_dem = cells.has_dem_contacts ? zd / n : nan;
    s.mean_nb = nb / n;
    s.mean_omega_tot = omega / n;
    s.mean_phi_local = phi / n;
    return s;
}

}  // namespace sizetopo::stats
