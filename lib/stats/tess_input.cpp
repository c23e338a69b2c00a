// tess.h5 + packing -> CellComplex, with the provenance and size checks.
#include "stats/tess_input.hpp"
#include <cmath>
#include "core/error.hpp"
#include "io/provenance.hpp"

namespace sizetopo::stats {

namespace {
// The SHA-256 values of the inputs named by the last tessellate record of the chain.
std::vector<std::string> tessellated_inputs(const std::vector<io::ProvenanceRecord>& chain, bool& found) {
    found = false;
    std::vector<std::string> shas;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        if (it->get("tool") != "tessellate") continue;
        found = true;
        for (const auto& [key, value] : it->fields)
            if (key.rfind("input.", 0) == 0 && key.size() > 7 && key.compare(key.size() - 7, 7, ".sha256") == 0) shas.push_back(value);
        break;
    }
    return shas;
}
}  // namespace

CellComplex read_cells(const io::Packing& packing, const io::H5In& tess, const CellInputOptions& options,
                       CellInputInfo& info) {
    const long n = long(packing.size());
    if (auto attr = tess.attr_double("/parameters", "n_particles"); attr && long(*attr) != n)
        data_error(tess.where("/parameters n_particles"), "tessellation of " + std::to_string(long(*attr)) +
                                                              " particles, but " + packing.source + " holds " + std::to_string(n));
    const auto volume_shape = tess.shape("/cells/volume");
    if (volume_shape.size() != 1 || long(volume_shape[0]) != n)
        data_error(tess.where("/cells/volume"), std::to_string(volume_shape.empty() ? 0 : volume_shape[0]) +
                                                    " cells, but " + packing.source + " holds " + std::to_string(n) + " particles");
    if (options.check_provenance) {
        bool found = false;
        const auto shas = tessellated_inputs(io::read_provenance(tess), found);
        if (!found)
            data_error(tess.where("/parameters/provenance"), "no tessellate record, so it cannot be matched to " + packing.source +
                                                                 " (use --no-provenance-check to accept it)");
        bool match = false;
        for (const auto& s : shas) match = match || s == packing.sha256;
        if (!match)
            data_error(tess.name(), "was not made from " + packing.source + " (its tessellate record names input SHA-256 " +
                                        (shas.empty() ? std::string("none") : shas.front().substr(0, 12)) + "..., the packing's is " +
                                        packing.sha256.substr(0, 12) + "...)");
    }

    CellComplex c;
    c.edges = packing.edges;
    c.periodic = packing.periodic;
    c.position = packing.position;
    c.radius = packing.radius;
    c.id = packing.id;
    if (c.id.size() != c.radius.size()) {
        c.id.resize(c.radius.size());
        for (std::size_t i = 0; i < c.id.size(); ++i) c.id[i] = std::int64_t(i);
    }
    if (options.r0_override > 0) {
        c.r0 = options.r0_override;
        info.r0_source = "--r0";
    } else if (auto r0 = packing.parameters.number("r0"); r0 && *r0 > 0) {
        c.r0 = *r0;
        info.r0_source = "packing /parameters r0";
    } else {
        double sum = 0;
        for (double r : packing.radius) sum += r;
        c.r0 = sum / packing.size();
        info.r0_source = "mean radius";
    }

    c.cell_volume = tess.read_doubles("/cells/volume", {n});
    const auto status = tess.read_ints("/cells/status", {n});
    c.status.assign(status.begin(), status.end());
    c.offsets = tess.read_ints("/cells/neighbour_offsets", {n + 1});
    c.neighbours = tess.read_ints("/cells/neighbours", {-1});
    const long k = long(c.neighbours.size());
    c.gap = tess.read_doubles("/faces/gap", {k});
    c.face_area = tess.read_doubles("/faces/area", {k});
    info.tess_method = tess.attr_string("/parameters", "method").value_or("unknown");
    info.tess_area_threshold = tess.attr_double("/parameters", "area_threshold").value_or(0.0);
    c.tess_area_threshold = info.tess_area_threshold;

    if (options.use_dem_contacts && !packing.contacts.pairs.empty()) {
        c.has_dem_contacts = true;
        c.dem_contacts = packing.contacts.pairs;
    }
    c.validate(tess.name());
    return c;
}

}  // namespace sizetopo::stats
