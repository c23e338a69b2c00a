// Reads what fitparams needs from one localstats output (local.h5): the bulk particles' Omega_tot,
// Z and n_b, the gaps of their non-contacting neighbours, and the run's (Ad, sigma, distribution, seed).
#pragma once
#include <string>
#include "fit/group_params.hpp"

namespace sizetopo::io { class H5In; }

namespace sizetopo::fit {

/// Reads local.h5 at `path` ("-": stdin). The grouping keys come from /parameters (copied there
/// from the packing by localstats), else from the provenance chain's param.ad / param.sigma /
/// param.distribution / param.seed. Bad-data errors name the file and dataset: missing keys,
/// mismatched lengths, no bulk particles.
RunSample read_run_sample(const std::string& path);
RunSample read_run_sample(const io::H5In& in);

}  // namespace sizetopo::fit
