// tessellate: the exact navigation map (or the radical tessellation) of a sphere packing.
#include <algorithm>
#include <cmath>
#include <iostream>
#include "cli/app.hpp"
#include "core/error.hpp"
#include "io/csv.hpp"
#include "io/output_file.hpp"
#include "io/packing.hpp"
#include "io/provenance.hpp"
#include "io/run_checks.hpp"
#include "io/tess_format.hpp"
#include "tess/backend.hpp"
#include "tess/tessellation.hpp"

using namespace sizetopo;

namespace {

io::Tessellation to_file_layout(const io::Packing& packing, const tess::Result& r, const tess::Options& opt) {
    io::Tessellation t;
    t.volume = r.volume;
    t.phi_local = r.phi_local;
    t.status = r.status;
    t.neighbour_offsets = r.neighbour_offsets;
    t.neighbours = r.neighbours;
    t.image_shift = r.image_shift;
    t.face_area = r.face_area;
    t.gap = r.gap;
    t.position = packing.position;
    t.radius = packing.radius;
    t.max_distance = r.max_distance;
    t.wall_area = r.wall_area;
    t.face_solid_angle = r.face_solid_angle;
    t.face_volume = r.face_volume;
    t.method = opt.method;
    t.floor = opt.floor == tess::Floor::clip ? "clip" : "object";
    t.top_clip = opt.top_clip;
    t.area_threshold = opt.area_threshold;
    t.open_top_height = r.open_top_height;
    return t;
}

void write_csvs(const io::Packing& packing, const tess::Result& r, const io::Provenance& prov,
                const std::string& cells_csv, const std::string& faces_csv) {
    if (!cells_csv.empty()) {
        io::CsvWriter csv({"id", "volume", "phi_local", "n_neighbours", "status"});
        csv.meta(prov.csv_metadata());
        csv.meta("unit.volume", "m^3");
        for (std::size_t i = 0; i < r.size(); ++i)
            csv.row({std::to_string(packing.id[i]), io::format_double(r.volume[i]), io::format_double(r.phi_local[i]),
                     std::to_string(r.neighbour_offsets[i + 1] - r.neighbour_offsets[i]), std::to_string(r.status[i])});
        csv.commit(cells_csv);
    }
    if (!faces_csv.empty()) {
        io::CsvWriter csv({"i", "j", "area", "gap", "solid_angle", "volume"});
        csv.meta(prov.csv_metadata());
        csv.meta("unit.area", "m^2");
        csv.meta("unit.gap", "m");
        csv.meta("unit.solid_angle", "sr");
        csv.meta("unit.volume", "m^3");
        for (std::size_t i = 0; i < r.size(); ++i)
            for (auto k = r.neighbour_offsets[i]; k < r.neighbour_offsets[i + 1]; ++k) {
                const std::size_t f = static_cast<std::size_t>(k);
                csv.row({std::to_string(i), std::to_string(r.neighbours[f]), io::format_double(r.face_area[f]), io::format_double(r.gap[f]),
                         io::format_double(r.face_solid_angle[f]), io::format_double(r.face_volume[f])});
            }
        csv.commit(faces_csv);
    }
}

}  // namespace

int main(int argc, char** argv) {
    cli::CommonOptions common;
    tess::Options opt;
    std::string input, output, floor = "clip", cells_csv, faces_csv;
    double top_clip = std::nan("");
    const cli::ToolInfo info{
        "tessellate",
        "Computes the exact navigation map (additively weighted / set Voronoi tessellation, Richard et al. 2001) of a "
        "sphere packing: per sphere the cell volume V_c, phi_local = 4/3 pi r^3 / V_c, status flags, and per face the "
        "neighbour, its periodic image, the face area and the pair's surface gap. Volumes are exact to quadrature "
        "precision (~1e-12) and neighbour sets exact (docs/tessellation-method.md). x and y are periodic when the "
        "packing says so; the floor z = 0 clips the cells (or is an object with --floor object); without --top-clip the "
        "top is free and cells reaching above the packing are flagged unbounded (volume NaN). "
        "--method radical computes the radical (Laguerre) tessellation instead, for comparison only.",
        "  tessellate packing.h5 -o tess.h5\n"
        "  tessellate packing.h5 -o tess.h5 --top-clip 2e-4 --cells-csv cells.csv --faces-csv faces.csv\n"
        "  deposit ... -o - | tee packing.h5 | tessellate - -o - | localstats packing.h5 - -o local.h5\n"
        "  tessellate packing.h5 -o radical.h5 --method radical"};
    return cli::run_tool(argc, argv, info, cli::threads, common,
        [&](CLI::App& app) {
            app.add_option("packing", input, "packing.h5 (H5MD), or - for stdin")->required();
            app.add_option("-o,--output", output, "tess.h5, or - for stdout")->required();
            app.add_option("--top-clip", top_clip, "clip the cells at the plane z = H (m); default: free top, cells reaching it unbounded");
            app.add_option("--floor", floor, "the floor z = 0: clip (a clip plane, default) or object (owns the region nearer to it)")
                ->check(CLI::IsMember({"clip", "object"}));
            app.add_option("--method", opt.method, "navigation (default: the navigation map) or radical (Laguerre; not the navigation map)")
                ->check(CLI::IsMember(tess::backend_names()));
            app.add_option("--area-threshold", opt.area_threshold,
                           "drop faces smaller than this fraction of their cell's total face area from the neighbour lists "
                           "(default 0: every face; the paper's n_b depends on it)")
                ->check(CLI::Range(0.0, 0.999));
            app.add_option("--max-reach", opt.max_reach,
                           "a cell whose neighbour search must reach more than r + r_max + this (in mean radii) from its "
                           "centre is reported unbounded, without faces: an isolated sphere (default 32)")
                ->check(CLI::PositiveNumber);
            app.add_option("--cells-csv", cells_csv, "also write id,volume,phi_local,n_neighbours,status per cell");
            app.add_option("--faces-csv", faces_csv, "also write i,j,area,gap per face (each pair once from each side)");
        },
        [&] {
            if (std::isfinite(top_clip) && !(top_clip > 0.0)) usage_error("--top-clip must be a height > 0 (m)");
            if (!std::isnan(top_clip) && !std::isfinite(top_clip)) usage_error("--top-clip must be finite");
            opt.top_clip = top_clip;
            opt.floor = floor == "object" ? tess::Floor::object : tess::Floor::clip;
            opt.threads = common.thread_count();
            io::check_outputs({{"-o", output}, {"--cells-csv", cells_csv}, {"--faces-csv", faces_csv}});
            io::Packing packing = io::read_packing(input);
            io::warn_if_not_at_rest("tessellate", packing.source, packing.parameters, packing.provenance);
            packing.complete();
            tess::Input in;
            in.positions = packing.position;
            in.radii = packing.radius;
            in.box = Vec3(packing.edges[0], packing.edges[1], packing.edges[2]);
            in.periodic = packing.periodic;
            const tess::Result result = tess::tessellate(in, opt, packing.source);
            {   // Overlaps beyond contact: DEM (JKR) overlaps are below 1 % of a radius (docs/tessellate.md).
                constexpr double overlap_limit = 0.1;  // of the smaller radius
                std::size_t pairs = 0, worst_i = 0, worst_j = 0;
                double worst = 0;
                for (std::size_t i = 0; i + 1 < result.neighbour_offsets.size(); ++i)
                    for (auto k = result.neighbour_offsets[i]; k < result.neighbour_offsets[i + 1]; ++k) {
                        const auto j = std::size_t(result.neighbours[k]);
                        const double f = -result.gap[k] / std::min(packing.radius[i], packing.radius[j]);
                        if (i >= j || !(f > overlap_limit)) continue;
                        ++pairs;
                        if (f > worst) { worst = f; worst_i = i; worst_j = j; }
                    }
                if (pairs > 0)
                    std::cerr << "tessellate: warning: " << packing.source << ": " << pairs << " pair(s) of spheres overlap by more than "
                              << overlap_limit * 100 << " % of the smaller radius (worst: spheres " << worst_i << " and " << worst_j
                              << ", " << std::lround(worst * 100) << " %); is this a packing?\n";
            }
            io::Provenance prov;
            prov.input(packing.source, packing.sha256, packing.provenance);
            prov.param("method", opt.method);
            prov.param("floor", floor);
            prov.param("top_clip", opt.top_clip);
            prov.param("area_threshold", opt.area_threshold);
            prov.param("max_reach", opt.max_reach);
            io::write_tessellation(to_file_layout(packing, result, opt), output, prov);
            write_csvs(packing, result, prov, cells_csv, faces_csv);
        });
}
