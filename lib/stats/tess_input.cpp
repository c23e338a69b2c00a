// tess.h5 + packing -> CellComplex, with the provenance and size checks.
#include "stats/tess_input.hpp"
#include <cmath>
#include "core/error.hpp"

namespace sizetopo::stats {

CellComplex read_cells(const io::Packing& packing, const io::Tessellation& tess, const CellInputOptions& options,
                       CellInputInfo& info) {
    const std::size_t n = packing.size();
    if (tess.size() != n)
        data_error(tess.source + ": /cells/volume", std::to_string(tess.size()) + " cells, but " + packing.source +
                                                      " holds " + std::to_string(n) + " particles");
    if (options.check_provenance) {
        const std::string made_from = tess.packing_sha256();
        if (made_from.empty())
            data_error(tess.source + ": /parameters/provenance", "no tessellate record naming its input, so it cannot be matched to " +
                                                                     packing.source + " (use --no-provenance-check to accept it)");
        if (made_from != packing.sha256)
            data_error(tess.source, "was not made from " + packing.source + " (its tessellate record names input SHA-256 " +
                                        made_from.substr(0, 12) + "..., the packing's is " + packing.sha256.substr(0, 12) + "...)");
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

    c.cell_volume = tess.volume;
    c.status.assign(tess.status.begin(), tess.status.end());
    c.offsets = tess.neighbour_offsets;
    c.neighbours = tess.neighbours;
    c.gap = tess.gap;
    c.face_area = tess.face_area;
    c.face_solid_angle = tess.face_solid_angle;
    info.tess_method = tess.method;
    info.tess_area_threshold = tess.area_threshold;
    c.tess_area_threshold = info.tess_area_threshold;

    if (options.use_dem_contacts && !packing.contacts.pairs.empty()) {
        c.has_dem_contacts = true;
        c.dem_contacts = packing.contacts.pairs;
    }
    c.validate(tess.source);
    return c;
}

}  // namespace sizetopo::stats
