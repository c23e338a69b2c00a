// local.h5 -> RunSample: bulk values, contact-free gaps, grouping keys from parameters or provenance.
#include "fit/run_input.hpp"
#include <algorithm>
#include <cctype>
#include <cmath>
#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"
#include "io/parameter_set.hpp"
#include "io/provenance.hpp"
#include "io/run_checks.hpp"

namespace sizetopo::fit {

namespace {
double number_or_error(const io::H5In& in, const std::string& text, const std::string& key) {
    double v;
    if (!io::parse_number(text, v) || !std::isfinite(v))
        data_error(in.where("/parameters " + key), "expected a finite number, found '" + text + "'");
    return v;
}
}  // namespace

RunSample read_run_sample(const std::string& path) { return read_run_sample(io::H5In::open(path)); }

RunSample read_run_sample(const io::H5In& in) {
    RunSample run;
    run.source = in.name();
    const io::ParameterSet params = io::ParameterSet::read(in, "/parameters");
    const auto chain = io::read_provenance(in);

    const std::string ad = io::recorded_parameter(params, chain, "ad");
    if (ad.empty())
        data_error(in.where("/parameters"), "no adhesion number 'ad' (nor param.ad in the provenance), so the run cannot be grouped");
    run.ad = number_or_error(in, ad, "ad");
    if (run.ad < 0) data_error(in.where("/parameters ad"), "negative adhesion number " + ad);
    const std::string sigma = io::recorded_parameter(params, chain, "sigma");
    run.sigma = sigma.empty() ? 0.0 : number_or_error(in, sigma, "sigma");
    run.distribution = io::recorded_parameter(params, chain, "distribution");
    if (run.distribution.empty()) {
        if (run.sigma != 0) data_error(in.where("/parameters"), "no size 'distribution' for sigma = " + sigma);
        run.distribution = "mono";
    }
    std::transform(run.distribution.begin(), run.distribution.end(), run.distribution.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    const std::string seed = io::recorded_parameter(params, chain, "seed");
    double seed_value = 0;
    if (!seed.empty() && io::parse_number(seed, seed_value) && seed_value >= 0) run.seed = std::uint64_t(seed_value);
    // The packing's SHA-256 (first input of the localstats record) identifies the run; else this file's.
    run.identity = io::run_record(in).packing_sha256;

    const auto included = in.read_ints("/particles/included", {-1});
    const long n = long(included.size());
    const auto omega = in.read_doubles("/particles/omega_tot", {n});
    const auto z = in.read_ints("/particles/z_local", {n});
    const auto nb = in.read_ints("/particles/n_neighbours", {n});
    const auto radius = in.exists("/particles/r_over_r0") ? in.read_doubles("/particles/r_over_r0", {n}) : std::vector<double>{};
    const auto offsets = in.read_ints("/pairs/offsets", {n + 1});
    const long k = offsets.empty() ? 0 : long(offsets.back());
    const auto ds = in.read_doubles("/pairs/ds_over_r0", {k});
    const auto contact = in.read_ints("/pairs/in_contact", {k});
    const auto neighbours = in.read_ints("/pairs/neighbours", {k});
    const auto counted = in.exists("/pairs/counted") ? in.read_ints("/pairs/counted", {k}) : std::vector<std::int64_t>(k, 1);
    for (long i = 0; i < n; ++i) {
        if (!included[i]) continue;
        if (!std::isfinite(omega[i])) data_error(in.where("/particles/omega_tot"), "non-finite value for bulk particle " + std::to_string(i));
        run.omega_tot.push_back(omega[i]);
        run.z_local.push_back(int(z[i]));
        run.n_neighbours.push_back(int(nb[i]));
        if (!radius.empty()) run.r_over_r0.push_back(radius[i]);
        if (offsets[i] > offsets[i + 1] || offsets[i + 1] > k) data_error(in.where("/pairs/offsets"), "not a valid CSR offset array");
        for (auto e = offsets[i]; e < offsets[i + 1]; ++e) {
            const auto j = neighbours[e];
            if (j < 0 || j >= n) data_error(in.where("/pairs/neighbours"), "entry " + std::to_string(e) + " is not a particle index");
            // Each pair once (a pair of two bulk particles appears from both sides), so the gap sample
            // holds distinct pairs, as the confidence intervals assume.
            const bool first_side = !included[j] || i < j;
            if (first_side && counted[e] && !contact[e] && ds[e] > 0) run.gaps_over_r0.push_back(ds[e]);
        }
    }
    if (run.omega_tot.empty()) data_error(in.where("/particles/included"), "no bulk particles (included = 0 everywhere)");
    return run;
}

}  // namespace sizetopo::fit
