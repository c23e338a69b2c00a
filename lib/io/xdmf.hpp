// XDMF sidecars so ParaView and VisIt open our HDF5 files as point clouds with attributes.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace sizetopo::io {

class OutputStream;

/// One per-particle array: scalar (components 1) or vector (components 3), in the HDF5 file.
struct XdmfAttribute {
    std::string name;
    std::string dataset;  ///< absolute HDF5 path
    int components = 1;
    bool integer = false;
};

/// The sidecar of an HDF5 file: NAME.xmf for NAME.h5 (or .hdf5, .h5md), FILE.xmf for any other
/// name (so `-o fcc.data` never takes fcc.h5's fcc.xmf); when NAME.xmf exists and refers to
/// another file, FILE.xmf too. A sidecar never replaces another file's.
std::string xdmf_sidecar_path(const std::string& h5_target);

/// Writes the sidecar (xdmf_sidecar_path) of `h5_target` (nothing for "-"): Polyvertex topology over `positions`
/// (an [N][3] dataset, possibly in another file `positions_file`), plus `attributes`.
void write_xdmf_sidecar(const std::string& h5_target, size_t n, const std::string& positions_dataset,
                        const std::vector<XdmfAttribute>& attributes, const std::string& positions_file = "");

/// One frame of a time series: its time (s), row in the HDF5 `value` datasets and particle count.
struct XdmfFrame {
    double time = 0;
    std::size_t row = 0, count = 0;
};

/// Writes to `out` (the sidecar NAME.xmf of the HDF5 file `h5_file`, named relative to it) a
/// temporal collection with one Polyvertex grid per frame, each selecting the frame's first `count`
/// particles from [T][capacity][3] (positions, vector attributes) or [T][capacity] (scalar
/// attributes) datasets by hyperslab. `frame(k)` gives frame k of `frames`, in order; frames
/// without particles are left out (ParaView cannot show an empty grid). Streams: memory does not
/// grow with the number of frames.
void write_xdmf_time_series(OutputStream& out, const std::string& h5_file, std::size_t frames, std::size_t capacity,
                            const std::function<XdmfFrame(std::size_t)>& frame, const std::string& positions_dataset,
                            const std::vector<XdmfAttribute>& attributes);

}  // namespace sizetopo::io
