// Builds the CellComplex from packing.h5 and tess.h5 (layout in docs/formats.md), checking that
// the tessellation was made from this very packing (provenance SHA-256 and particle count).
#pragma once
#include <string>
#include "io/packing.hpp"
#include "io/tess_format.hpp"
#include "stats/cells.hpp"

namespace sizetopo::stats {

struct CellInputOptions {
    bool check_provenance = true;  ///< require tess.h5's tessellate record to name the packing's SHA-256
    double r0_override = 0;        ///< m; 0: /parameters r0 of the packing, else the mean radius
    bool use_dem_contacts = true;  ///< read /connectivity/contacts when present
};

/// What the reader learnt besides the cells (recorded in local.h5 and the CSV headers).
struct CellInputInfo {
    std::string r0_source;         ///< "packing /parameters r0", "mean radius" or "--r0"
    std::string tess_method;       ///< /parameters method of tess.h5
    double tess_area_threshold = 0;
};

/// The cells of `packing` with the tessellation `tess` (io::read_tessellation, which has checked
/// its layout). Bad-data errors name the file and dataset: a tess.h5 whose provenance does not
/// name this packing, or a cell count that differs from the particle count.
CellComplex read_cells(const io::Packing& packing, const io::Tessellation& tess, const CellInputOptions& options,
                       CellInputInfo& info);

}  // namespace sizetopo::stats
