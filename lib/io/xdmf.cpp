// XDMF 3 writer (Polyvertex grid, HDF data items referenced by file name relative to the .xmf).
#include "io/xdmf.hpp"
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include "io/output_file.hpp"

namespace sizetopo::io {

std::string xdmf_sidecar_path(const std::string& h5_target) {
    const std::filesystem::path target(h5_target);
    const std::string ext = target.extension().string();
    if (ext != ".h5" && ext != ".hdf5" && ext != ".h5md") return h5_target + ".xmf";
    const std::string short_name = replace_extension(h5_target, ".xmf");
    // An existing NAME.xmf that names none of this file's datasets belongs to another file
    // (e.g. NAME.hdf5 beside NAME.h5): leave it alone.
    std::ifstream in(short_name);
    if (!in) return short_name;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string own = ">" + target.filename().string() + ":";
    return text.find(own) != std::string::npos || text.find("Format=\"HDF\">") == std::string::npos ? short_name : h5_target + ".xmf";
}

void write_xdmf_sidecar(const std::string& h5_target, size_t n, const std::string& positions_dataset,
                        const std::vector<XdmfAttribute>& attributes, const std::string& positions_file) {
    if (h5_target == "-") return;
    const std::string file = std::filesystem::path(h5_target).filename().string();
    const std::string pos_file = positions_file.empty() ? file : std::filesystem::path(positions_file).filename().string();
    const std::string N = std::to_string(n);
    std::string x;
    x += "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
    x += "<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"particles\" GridType=\"Uniform\">\n";
    x += "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + N + "\" NodesPerElement=\"1\"/>\n";
    x += "   <Geometry GeometryType=\"XYZ\">\n    <DataItem Dimensions=\"" + N +
         " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + pos_file + ":" + positions_dataset + "</DataItem>\n   </Geometry>\n";
    for (const auto& a : attributes) {
        const std::string dims = a.components == 1 ? N : N + " " + std::to_string(a.components);
        x += "   <Attribute Name=\"" + a.name + "\" AttributeType=\"" + (a.components == 1 ? "Scalar" : "Vector") +
             "\" Center=\"Node\">\n    <DataItem Dimensions=\"" + dims + "\" NumberType=\"" + (a.integer ? "Int" : "Float") +
             "\" Precision=\"8\" Format=\"HDF\">" + file + ":" + a.dataset + "</DataItem>\n   </Attribute>\n";
    }
    x += "  </Grid>\n </Domain>\n</Xdmf>\n";
    write_output(xdmf_sidecar_path(h5_target), x);
}

namespace {
std::string format_time(double t) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", t);
    return buf;
}

/// Rows `row`, particles [0, count) of a [T][capacity] or [T][capacity][3] dataset.
std::string hyperslab(const std::string& file, const std::string& dataset, bool integer, int components,
                      std::size_t frames_in_file, std::size_t capacity, std::size_t row, std::size_t count) {
    const std::string T = std::to_string(frames_in_file), C = std::to_string(capacity), R = std::to_string(row),
                      N = std::to_string(count), K = std::to_string(components);
    const bool vector = components > 1;
    std::string x = "     <DataItem ItemType=\"HyperSlab\" Dimensions=\"" + N + (vector ? " " + K : "") + "\" Type=\"HyperSlab\">\n";
    x += vector ? "      <DataItem Dimensions=\"3 3\" Format=\"XML\">" + R + " 0 0 1 1 1 1 " + N + " " + K + "</DataItem>\n"
                : "      <DataItem Dimensions=\"3 2\" Format=\"XML\">" + R + " 0 1 1 1 " + N + "</DataItem>\n";
    x += "      <DataItem Dimensions=\"" + T + " " + C + (vector ? " " + K : "") + "\" NumberType=\"" + (integer ? "Int" : "Float") +
         "\" Precision=\"8\" Format=\"HDF\">" + file + ":" + dataset + "</DataItem>\n";
    x += "     </DataItem>\n";
    return x;
}
}  // namespace

void write_xdmf_time_series(OutputStream& out, const std::string& h5_file, std::size_t frames, std::size_t capacity,
                            const std::function<XdmfFrame(std::size_t)>& frame, const std::string& positions_dataset,
                            const std::vector<XdmfAttribute>& attributes) {
    const std::string file = std::filesystem::path(h5_file).filename().string();
    out.write("<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
              "<Xdmf Version=\"3.0\">\n <Domain>\n  <Grid Name=\"trajectory\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
    std::string x;
    for (std::size_t k = 0; k < frames; ++k) {
        const XdmfFrame f = frame(k);
        if (f.count == 0) continue;
        x.clear();
        const std::string N = std::to_string(f.count);
        x += "   <Grid Name=\"frame_" + std::to_string(f.row) + "\" GridType=\"Uniform\">\n";
        x += "    <Time Value=\"" + format_time(f.time) + "\"/>\n";
        x += "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + N + "\" NodesPerElement=\"1\"/>\n";
        x += "    <Geometry GeometryType=\"XYZ\">\n" +
             hyperslab(file, positions_dataset, false, 3, frames, capacity, f.row, f.count) + "    </Geometry>\n";
        for (const auto& a : attributes) {
            x += "    <Attribute Name=\"" + a.name + "\" AttributeType=\"" + (a.components == 1 ? "Scalar" : "Vector") +
                 "\" Center=\"Node\">\n" + hyperslab(file, a.dataset, a.integer, a.components, frames, capacity, f.row, f.count) +
                 "    </Attribute>\n";
        }
        x += "   </Grid>\n";
        out.write(x);
    }
    out.write("  </Grid>\n </Domain>\n</Xdmf>\n");
}

}  // namespace sizetopo::io
