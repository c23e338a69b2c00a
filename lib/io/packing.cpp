// H5MD 1.1 packing reader and writer.
#include "io/packing.hpp"
#include <cmath>
#include "core/error.hpp"
#include "core/version.hpp"
#include "io/h5.hpp"
#include "io/xdmf.hpp"

namespace sizetopo::io {

namespace {
const std::string P = "/particles/all";

void check_finite(const std::vector<Vec3>& v, const std::string& where, const std::string& what) {
    for (size_t i = 0; i < v.size(); ++i)
        if (!v[i].allFinite()) data_error(where, what + " of particle " + std::to_string(i) + " is not finite");
}
}  // namespace

void Packing::complete() {
    const size_t n = radius.size();
    if (velocity.empty()) velocity.assign(n, Vec3::Zero());
    if (angular_velocity.empty()) angular_velocity.assign(n, Vec3::Zero());
    if (id.empty()) { id.resize(n); for (size_t i = 0; i < n; ++i) id[i] = std::int64_t(i); }
}

void Packing::validate(const std::string& where) const {
    const size_t n = radius.size();
    if (n == 0) data_error(where, "empty packing (no particles)");
    if (position.size() != n) data_error(where, P + "/position has " + std::to_string(position.size()) + " rows for " + std::to_string(n) + " radii");
    if (!velocity.empty() && velocity.size() != n) data_error(where, P + "/velocity: wrong number of rows");
    if (!angular_velocity.empty() && angular_velocity.size() != n) data_error(where, P + "/angular_velocity: wrong number of rows");
    if (!id.empty() && id.size() != n) data_error(where, P + "/id: wrong number of entries");
    for (size_t i = 0; i < n; ++i) {
        const double r = radius[i];
        if (std::isnan(r)) data_error(where + ": " + P + "/radius", "particle " + std::to_string(i) + " has NaN radius");
        if (!std::isfinite(r)) data_error(where + ": " + P + "/radius", "particle " + std::to_string(i) + " has infinite radius");
        if (r <= 0) data_error(where + ": " + P + "/radius", "particle " + std::to_string(i) + " has non-positive radius " + format_double(r));
    }
    check_finite(position, where + ": " + P + "/position", "position");
    check_finite(velocity, where + ": " + P + "/velocity", "velocity");
    check_finite(angular_velocity, where + ": " + P + "/angular_velocity", "angular velocity");
    for (int k = 0; k < 3; ++k) {
        if (periodic[k] && !(edges[k] > 0 && std::isfinite(edges[k])))
            data_error(where + ": " + P + "/box/edges", "periodic axis " + std::string(1, "xyz"[k]) + " needs a positive finite edge, got " + format_double(edges[k]));
    }
    for (size_t c = 0; c < contacts.size(); ++c)
        for (auto j : contacts.pairs[c])
            if (j < 0 || size_t(j) >= n) data_error(where + ": /connectivity/contacts", "contact " + std::to_string(c) + " names particle " + std::to_string(j) + " outside 0.." + std::to_string(n - 1));
}

Packing read_packing(const std::string& path) { return read_packing(H5In::open(path)); }

Packing read_packing(const H5In& in) {
    Packing p;
    p.source = in.name();
    p.sha256 = in.sha256();
    if (!in.exists(P)) data_error(in.name(), "not a packing: group " + P + " is missing");
    p.radius = in.read_doubles(P + "/radius", {-1});
    const long n = long(p.radius.size());
    p.position = in.read_vec3(P + "/position", n);
    if (in.exists(P + "/velocity")) p.velocity = in.read_vec3(P + "/velocity", n);
    if (in.exists(P + "/angular_velocity")) p.angular_velocity = in.read_vec3(P + "/angular_velocity", n);
    if (in.exists(P + "/id")) p.id = in.read_ints(P + "/id", {n});
    const auto edges = in.read_doubles(P + "/box/edges", {3});
    for (int k = 0; k < 3; ++k) p.edges[k] = edges[k];
    const auto boundary = in.attr_strings(P + "/box", "boundary");
    if (boundary.size() != 3) data_error(in.where(P + "/box"), "attribute 'boundary' must hold 3 strings");
    for (int k = 0; k < 3; ++k) {
        if (boundary[k] != "periodic" && boundary[k] != "none")
            data_error(in.where(P + "/box"), "boundary '" + boundary[k] + "' is neither 'periodic' nor 'none'");
        p.periodic[k] = boundary[k] == "periodic";
    }
    const std::string C = "/connectivity/contacts";
    if (in.exists(C)) {
        const auto pairs = in.read_ints(C, {-1, 2});
        const long m = long(pairs.size() / 2);
        for (long c = 0; c < m; ++c) p.contacts.pairs.push_back({pairs[2 * c], pairs[2 * c + 1]});
        auto opt = [&](const std::string& name, std::vector<double>& dst) {
            if (in.exists("/connectivity/" + name)) dst = in.read_doubles("/connectivity/" + name, {m});
        };
        opt("overlap", p.contacts.overlap);
        opt("contact_radius", p.contacts.contact_radius);
        opt("normal_force", p.contacts.normal_force);
        opt("tangential_force", p.contacts.tangential_force);
        opt("rolling_torque", p.contacts.rolling_torque);
    }
    p.parameters = ParameterSet::read(in, "/parameters");
    for (const auto& name : in.children("/observables")) p.observables[name] = in.read_doubles("/observables/" + name, {-1});
    p.provenance = read_provenance(in);
    p.validate(in.name());
    p.complete();
    return p;
}

void write_packing(const Packing& packing, const std::string& target, const Provenance& provenance,
                   ContactPrecision contacts) {
    Packing p = packing;
    p.complete();
    p.validate(target);
    H5Out out;
    // H5MD 1.1 §"H5MD metadata": /h5md with version, author and creator.
    out.group("/h5md");
    out.attr("/h5md", "version", std::vector<std::int64_t>{1, 1});
    out.group("/h5md/author");
    out.attr("/h5md/author", "name", std::string("sizetopo user"));
    out.group("/h5md/creator");
    out.attr("/h5md/creator", "name", std::string("sizetopo"));
    out.attr("/h5md/creator", "version", std::string(version_string()));
    out.group(P + "/box");
    out.attr(P + "/box", "dimension", std::int64_t(3));
    std::vector<std::string> boundary;
    for (int k = 0; k < 3; ++k) boundary.push_back(p.periodic[k] ? "periodic" : "none");
    out.attr(P + "/box", "boundary", boundary);
    out.write(P + "/box/edges", std::vector<double>(p.edges.begin(), p.edges.end()), "m");
    out.write(P + "/position", p.position, "m");
    out.write(P + "/radius", p.radius, "m");
    out.write(P + "/velocity", p.velocity, "m s-1");
    out.write(P + "/angular_velocity", p.angular_velocity, "rad s-1");
    out.write(P + "/id", p.id);
    if (p.contacts.size() > 0 || !p.contacts.overlap.empty()) {
        std::vector<std::int64_t> flat;
        for (auto& c : p.contacts.pairs) { flat.push_back(c[0]); flat.push_back(c[1]); }
        out.write_table("/connectivity/contacts", flat, 2);
        auto opt = [&](const std::string& name, const std::vector<double>& v, const char* unit) {
            if (v.empty()) return;
            if (contacts == ContactPrecision::single_precision) out.write_single("/connectivity/" + name, v, unit);
            else out.write("/connectivity/" + name, v, unit);
        };
        opt("overlap", p.contacts.overlap, "m");
        opt("contact_radius", p.contacts.contact_radius, "m");
        opt("normal_force", p.contacts.normal_force, "N");
        opt("tangential_force", p.contacts.tangential_force, "N");
        opt("rolling_torque", p.contacts.rolling_torque, "N m");
    }
    out.group("/parameters");
    p.parameters.write(out, "/parameters");
    for (auto& [name, series] : p.observables) out.write("/observables/" + name, series);
    provenance.write(out);
    out.commit(target);
    write_xdmf_sidecar(target, p.size(), P + "/position",
                       {{"radius", P + "/radius", 1, false},
                        {"velocity", P + "/velocity", 3, false},
                        {"angular_velocity", P + "/angular_velocity", 3, false},
                        {"id", P + "/id", 1, true}});
}

}  // namespace sizetopo::io
