// XDMF sidecars so ParaView and VisIt open our HDF5 files as point clouds with attributes.
#pragma once
#include <string>
#include <vector>

namespace sizetopo::io {

/// One per-particle array: scalar (components 1) or vector (components 3), in the HDF5 file.
struct XdmfAttribute {
    std::string name;
    std::string dataset;  ///< absolute HDF5 path
    int components = 1;
    bool integer = false;
};

/// Writes NAME.xmf beside `h5_target` (nothing for "-"): Polyvertex topology over `positions`
/// (an [N][3] dataset, possibly in another file `positions_file`), plus `attributes`.
void write_xdmf_sidecar(const std::string& h5_target, size_t n, const std::string& positions_dataset,
                        const std::vector<XdmfAttribute>& attributes, const std::string& positions_file = "");

}  // namespace sizetopo::io
