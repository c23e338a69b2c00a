// Readers of local.h5 and mc.h5 for compare.
#include "compare/inputs.hpp"
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include "core/error.hpp"
#include "core/size_distribution.hpp"
#include "fit/group_params.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"
#include "io/parameter_set.hpp"
#include "io/provenance.hpp"

namespace sizetopo::compare {

std::string CaseKey::id() const {
    return fit::case_id(distribution, sigma, ad);
}

std::string CaseKey::legend() const {
    const std::string prefix = legend_prefix(distribution);
    return prefix + " σ=" + io::format_double(sigma) + (ad > 0 ? " Ad=" + io::format_double(ad) : std::string(" non-adh."));
}

bool CaseKey::operator<(const CaseKey& o) const {
    return std::tie(distribution, sigma, ad) < std::tie(o.distribution, o.sigma, o.ad);
}
bool CaseKey::operator==(const CaseKey& o) const {
    return distribution == o.distribution && sigma == o.sigma && ad == o.ad;
}

namespace {
// The first of `paths` that exists, or "" .
std::string first_existing(const io::H5In& in, std::initializer_list<const char*> paths) {
    for (const char* p : paths) if (in.exists(p)) return p;
    return "";
}

std::vector<double> required(const io::H5In& in, std::initializer_list<const char*> paths, long n = -1) {
    const std::string p = first_existing(in, paths);
    if (p.empty()) data_error(in.name(), std::string("required dataset ") + *paths.begin() + " is missing (is this a local.h5 from localstats?)");
    const auto shape = in.shape(p);
    if (shape.size() != 1) data_error(in.where(p), "expected a one-dimensional dataset");
    // Integer datasets (counts, flags) are read as numbers too.
    std::vector<double> v;
    try {
        v = in.read_doubles(p, {n});
    } catch (const Error&) {
        const auto ints = in.read_ints(p, {n});
        v.assign(ints.begin(), ints.end());
    }
    return v;
}

double number_or(const std::string& text, double fallback) {
    double v;
    return io::parse_number(text, v) ? v : fallback;
}

// The value of option `opt` on a shell-quoted command line ("--row a=1" or "--row=a=1").
std::string option_value(const std::string& command_line, const std::string& opt) {
    std::istringstream s(command_line);
    std::string tok, prev;
    while (s >> tok) {
        if (tok.size() >= 2 && tok.front() == '\'' && tok.back() == '\'') tok = tok.substr(1, tok.size() - 2);
        if (prev == opt) return tok;
        if (tok.rfind(opt + "=", 0) == 0) return tok.substr(opt.size() + 1);
        prev = tok;
    }
    return "";
}
}  // namespace

DemCase read_dem_run(const io::H5In& in) {
    const auto chain = io::read_provenance(in);
    const io::ParameterSet params = io::ParameterSet::read(in, "/parameters");
    const auto lookup = [&](const std::string& key) { return io::recorded_parameter(params, chain, key); };
    DemCase c;
    c.sources = {in.name()};
    c.key.distribution = lookup("distribution");
    if (c.key.distribution.empty()) data_error(in.name(), "no size distribution in /parameters or the provenance chain");
    c.key.sigma = number_or(lookup("sigma"), NAN);
    if (std::isnan(c.key.sigma)) data_error(in.name(), "no sigma in /parameters or the provenance chain");
    const double gamma = number_or(lookup("gamma"), NAN);
    c.key.ad = gamma == 0.0 ? 0.0 : number_or(lookup("ad"), NAN);
    if (std::isnan(c.key.ad)) data_error(in.name(), "no Ad in /parameters or the provenance chain");

    const auto r = required(in, {"/particles/r_over_r0"});
    const long n = long(r.size());
    const auto phi = required(in, {"/particles/phi_local"}, n);
    const auto z = required(in, {"/particles/z_local"}, n);
    const auto nb = required(in, {"/particles/n_neighbours"}, n);
    const auto omega = required(in, {"/particles/omega_tot"}, n);
    const auto included = required(in, {"/particles/included"}, n);
    for (long i = 0; i < n; ++i) {
        if (included[i] == 0) continue;
        c.r.push_back(r[i]); c.phi.push_back(phi[i]); c.z.push_back(z[i]); c.nb.push_back(nb[i]); c.omega.push_back(omega[i]);
    }
    for (auto [name, to] : {std::pair{"/particles/phi_cone", &c.cone_paper}, std::pair{"/particles/phi_cone_faces", &c.cone_faces},
                            std::pair{"/particles/phi_cone_occlusion", &c.cone_occlusion}}) {
        if (!in.exists(name)) continue;
        const auto cone = required(in, {name}, n);
        for (long i = 0; i < n; ++i)
            if (included[i] != 0) to->push_back(cone[i] / phi[i]);
    }
    if (c.r.empty()) data_error(in.name(), "no bulk particles (/particles/included is all 0)");
    return c;
}

std::vector<DemCase> pool_by_case(std::vector<DemCase> runs) {
    std::sort(runs.begin(), runs.end(), [](const DemCase& a, const DemCase& b) {
        return a.key < b.key || (a.key == b.key && a.sources < b.sources);
    });
    std::vector<DemCase> pooled;
    for (auto& run : runs) {
        if (pooled.empty() || !(pooled.back().key == run.key)) { pooled.push_back(std::move(run)); continue; }
        DemCase& p = pooled.back();
        auto append = [](std::vector<double>& to, const std::vector<double>& from) { to.insert(to.end(), from.begin(), from.end()); };
        append(p.r, run.r); append(p.phi, run.phi); append(p.z, run.z); append(p.nb, run.nb); append(p.omega, run.omega);
        append(p.cone_paper, run.cone_paper); append(p.cone_faces, run.cone_faces); append(p.cone_occlusion, run.cone_occlusion);
        p.sources.insert(p.sources.end(), run.sources.begin(), run.sources.end());
    }
    return pooled;
}

ModelCase read_model(const io::H5In& in) {
    ModelCase m;
    m.source = in.name();
    const io::ParameterSet ps = io::ParameterSet::read(in, "/parameters");
    m.key.distribution = ps.as_text("distribution");
    if (m.key.distribution.empty() || !in.exists("/pdf/phi_local/edges"))
        data_error(in.name(), "not a granocentric-mc output (no /parameters distribution or /pdf/phi_local)");
    m.key.sigma = ps.number("sigma").value_or(0.0);
    if (const std::string r = ps.as_text("redistribute"); !r.empty()) m.redistribution = r;
    // Ad is not a model parameter: it is the case of the params.csv row the run was made from, which
    // granocentric-mc records (param case_ad); a run of an older version says it in its --row ad=....
    for (const auto& rec : io::read_provenance(in)) {
        if (rec.get("tool") != "granocentric-mc") continue;
        if (const double ad = number_or(rec.get("param.case_ad"), NAN); std::isfinite(ad)) {
            m.key.ad = ad;
            m.ad_known = true;
            continue;
        }
        const std::string row = option_value(rec.get("command_line"), "--row");
        std::istringstream s(row);
        for (std::string kv; std::getline(s, kv, ',');)
            if (kv.rfind("ad=", 0) == 0) { m.key.ad = number_or(kv.substr(3), NAN); m.ad_known = std::isfinite(m.key.ad); }
    }
    const auto counts = [&](const std::string& g) {
        const auto v = required(in, {(g + "/value").c_str()});
        return PiecewiseCdf::from_weighted(v, required(in, {(g + "/count").c_str()}, long(v.size())));
    };
    m.nb = counts("/pdf/n_b");
    m.z = counts("/pdf/z");
    m.phi_edges = required(in, {"/pdf/phi_local/edges"});
    const auto phi_count = required(in, {"/pdf/phi_local/count"}, long(m.phi_edges.size()) - 1);
    m.phi_density = required(in, {"/pdf/phi_local/density"}, long(m.phi_edges.size()) - 1);
    m.phi = PiecewiseCdf::from_histogram(m.phi_edges, phi_count);
    const auto om_edges = required(in, {"/pdf/omega_tot/edges"});
    m.omega = PiecewiseCdf::from_histogram(om_edges, required(in, {"/pdf/omega_tot/count"}, long(om_edges.size()) - 1));
    m.profile_r = required(in, {"/profiles/r_over_r0"});
    const long bins = long(m.profile_r.size());
    m.profile_phi = required(in, {"/profiles/phi_mean"}, bins);
    m.profile_z = required(in, {"/profiles/z_mean"}, bins);
    m.profile_nb = required(in, {"/profiles/nb_mean"}, bins);
    m.phi_global = in.attr_double("/summary", "phi_global").value_or(NAN);
    m.v_c_max_share = in.attr_double("/summary", "v_c_max_share").value_or(NAN);
    m.z_mean = in.attr_double("/summary", "z_mean").value_or(NAN);
    m.nb_mean = in.attr_double("/summary", "nb_mean").value_or(NAN);
    return m;
}

}  // namespace sizetopo::compare
