// XDMF 3 writer (Polyvertex grid, HDF data items referenced by file name relative to the .xmf).
#include "io/xdmf.hpp"
#include <filesystem>
#include "io/output_file.hpp"

namespace sizetopo::io {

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
    write_output(replace_extension(h5_target, ".xmf"), x);
}

}  // namespace sizetopo::io
