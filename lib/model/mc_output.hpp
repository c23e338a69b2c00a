// What granocentric-mc writes: mc.h5 (parameters, provenance, summary, PDFs, profiles, optional
// per-cell samples), the profiles CSV (the columns of localstats' profiles.csv) and the summary CSV.
#pragma once
#include <string>
#include "io/csv.hpp"
#include "io/provenance.hpp"
#include "model/monte_carlo.hpp"

namespace sizetopo::model {

/// Records every effective model and run parameter in `prov`.
void record_parameters(io::Provenance& prov, const ModelParams& p, const RunSettings& s);

/// The size profiles: r_over_r0, count, phi_mean, phi_sem, z_mean, z_sem, nb_mean, nb_sem,
/// omega_tot_mean, omega_tot_sem (sr), flagged_fraction; global phi and means as metadata.
io::CsvWriter profiles_csv(const McStatistics& s, const io::Provenance& prov);

/// The one-row summary: n_cells, nb_mean, nb_sem, z_mean, z_sem, phi_local_mean, phi_local_sem,
/// phi_global, omega_tot_mean_over_pi, flagged_fraction, then saturated_fraction, nb_slope,
/// nb_intercept (least-squares n_b = nb_intercept + nb_slope r).
io::CsvWriter summary_csv(const McStatistics& s, const io::Provenance& prov);

/// Writes mc.h5 to `target` ("-": stdout) atomically.
void write_mc_h5(const std::string& target, const ModelParams& p, const RunSettings& settings, const RunResult& r,
                 const io::Provenance& prov);

}  // namespace sizetopo::model
