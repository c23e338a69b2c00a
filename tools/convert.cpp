// convert: packings to and from LAMMPS dumps, x y z r text, CSV and extended XYZ.
#include "cli/app.hpp"
#include "core/error.hpp"
#include "io/convert.hpp"

using namespace sizetopo;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    io::ConvertOptions opt;
    std::string from, to, box, periodic, unit;
    std::vector<std::string> params;
    const cli::ToolInfo info{
        "convert",
        "Converts sphere packings between sizetopo's packing.h5 (H5MD 1.1) and text formats: plain 'x y z r', "
        "CSV (x,y,z,radius[,id]), LAMMPS 'dump custom' (id x y z radius; box and periodicity from the header; last frame) "
        "and extended XYZ for OVITO. Formats are guessed from extensions unless given.",
        "  convert run.dump -o packing.h5 --length-unit um\n"
        "  convert spheres.xyzr --box 200e-6,200e-6,1e-3 -o packing.h5\n"
        "  convert packing.h5 -o packing.xyz            # extended XYZ for OVITO\n"
        "  convert packing.h5 --contact-precision single -o compact.h5   # contacts' quantities as float32\n"
        "  convert final.dump -o packing.h5 --param ad=0.6 --param sigma=0.4 --param distribution=gaussian --param seed=1\n"
        "  cat packing.h5 | convert - --to lammps-dump -o -"};
    return cli::run_tool(argc, argv, info, 0, common,
        [&](CLI::App& app) {
            app.add_option("input", opt.input, "input packing, or - for stdin")->required();
            app.add_option("-o,--output", opt.output, "output file, or - for stdout")->required();
            app.add_option("--from", from, "input format: h5, xyzr, csv, lammps-dump, extxyz")->check(CLI::IsMember({"h5", "xyzr", "csv", "lammps-dump", "extxyz"}));
            app.add_option("--to", to, "output format: h5, lammps-dump, extxyz, csv, xyzr")->check(CLI::IsMember({"h5", "xyzr", "csv", "lammps-dump", "extxyz"}));
            app.add_option("--box", box, "box edges LX,LY,LZ for text input without one (in --length-unit)");
            app.add_option("--periodic", periodic, "periodic axes, e.g. x,y (default x,y; 'none' for none)");
            app.add_option("--length-unit", unit, "unit of lengths in text files: m, mm, um, nm (default: the unit the file records, else m)");
            cli::add_contact_precision_option(app, opt.contact_precision);
            app.add_option("--param", params, "KEY=VALUE into /parameters and the provenance, for packings made elsewhere "
                                              "(e.g. --param ad=0.6 --param sigma=0.4 --param distribution=gaussian); repeatable")->take_all()->allow_extra_args(false);
        },
        [&] {
            if (!from.empty()) opt.from = io::parse_packing_format(from);
            if (!to.empty()) opt.to = io::parse_packing_format(to);
            const double u = io::parse_length_unit(unit.empty() ? "m" : unit);
            opt.import.units_per_metre = u;
            opt.import.unit_given = !unit.empty();
            opt.export_units_per_metre = u;
            if (!box.empty()) {
                const auto b = cli::parse_list(box, "--box");
                if (b.size() != 3) usage_error("--box: expected LX,LY,LZ");
                for (double x : b) if (!(x > 0)) usage_error("--box: edges must be positive");
                opt.import.box = std::array<double, 3>{b[0], b[1], b[2]};
            }
            if (!periodic.empty()) {
                std::array<bool, 3> p{false, false, false};
                if (periodic != "none")
                    for (char c : periodic) {
                        if (c == 'x') p[0] = true; else if (c == 'y') p[1] = true; else if (c == 'z') p[2] = true;
                        else if (c != ',') usage_error("--periodic: expected axes like x,y, got '" + periodic + "'");
                    }
                opt.import.periodic = p;
            }
            for (const auto& kv : params) opt.params.push_back(io::parse_param(kv));
            io::convert_packing(opt);
        });
}
