// localstats: the paper's per-particle local statistics and size profiles from a packing and its tessellation.
#include <filesystem>
#include <optional>
#include <sstream>
#include "cli/app.hpp"
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"
#include "io/packing.hpp"
#include "io/provenance.hpp"
#include "io/run_checks.hpp"
#include "stats/local_stats.hpp"
#include "stats/local_output.hpp"
#include "stats/tess_input.hpp"

using namespace sizetopo;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    std::string packing_path, tess_path, output, profiles, particles, distributions, columns, bin_mode = "width";
    int bins = 10, pdf_bins = 40;
    double floor_z = 0;
    bool no_provenance_check = false;
    CLI::Option* floor_option = nullptr;
    stats::LocalStatsOptions opt;
    stats::CellInputOptions input_opt;
    const cli::ToolInfo info{
        "localstats",
        "Measures, per particle of a packing and its navigation-map tessellation, the local packing fraction "
        "phi_local = 4 pi r^3 / (3 V_c), the coordination number Z (geometric contacts d < r_i + r_j, or the DEM "
        "contact list), the neighbour number n_b, the total solid angle Omega_tot of the neighbours (paper Eq. 4 with "
        "each pair's actual gap) and, per neighbour pair, the gap d_s / r_p0; selects the bulk (interior cells at least "
        "--bulk-margin r_p0 above the floor and below a median-filtered height map of the top surface) and writes local.h5 "
        "(+ XDMF), size profiles in bins of r = r_p / r_p0, a particles CSV and PDF/CDF CSVs.",
        "  localstats packing.h5 tess.h5 -o local.h5 --profiles profiles.csv\n"
        "  localstats packing.h5 tess.h5 -o local.h5 --profiles - --bins 8 --bin-mode count --contact dem\n"
        "  localstats packing.h5 tess.h5 -o local.h5 --particles-csv particles.csv --columns id,r_over_r0,phi_local\n"
        "  tessellate packing.h5 -o - | localstats packing.h5 - -o local.h5 --distributions pdfs/\n"
        "  deposit ... -o - | tee packing.h5 | tessellate - -o - | localstats packing.h5 - -o local.h5"};
    return cli::run_tool(argc, argv, info, 0, common,
        [&](CLI::App& app) {
            app.add_option("packing", packing_path, "packing.h5, or - for stdin")->required();
            app.add_option("tess", tess_path, "tess.h5 made from that packing, or - for stdin")->required();
            app.add_option("-o,--output", output, "local.h5 (- for stdout)")->required();
            app.add_option("--profiles", profiles, "size-profile CSV (- for stdout)");
            app.add_option("--particles-csv", particles, "per-particle CSV (- for stdout)");
            app.add_option("--distributions", distributions, "directory for pdf_<quantity>.csv files (phi_local, n_neighbours, z_local, omega_tot, ds_over_r0)");
            app.add_option("--bins", bins, "size bins of the profiles (default 10)")->check(CLI::PositiveNumber);
            app.add_option("--bin-mode", bin_mode, "width (equal width in r, default) or count (equal count)")->check(CLI::IsMember({"width", "count"}));
            app.add_option("--pdf-bins", pdf_bins, "bins of the continuous PDFs (default 40)")->check(CLI::PositiveNumber);
            app.add_option("--contact", opt.pairs.contact, "contact criterion: geometric (d < r_i + r_j, default) or dem (the packing's contact list)");
            app.add_option("--contact-tolerance", opt.pairs.contact_tolerance, "geometric contact when d_s < T r_p0 (default 1e-6)")->check(CLI::NonNegativeNumber);
            app.add_option("--area-threshold", opt.pairs.area_threshold, "count a neighbour when its face area >= this fraction of the cell's face area (default 0: all)");
            app.add_option("--bulk-margin", opt.bulk.margin_over_r0, "bulk: centre at least this many r_p0 above the floor and below the surface (default 5; deposit's --bulk-margin)")->check(CLI::NonNegativeNumber);
            app.add_option("--margin", opt.bulk.margin_over_r0, "the old spelling of --bulk-margin")->check(CLI::NonNegativeNumber)->group("");
            app.add_option("--surface-cell", opt.bulk.surface_cell_over_r0, "bulk: side of a height-map column in r_p0 (default 2)");
            app.add_option("--surface-median", opt.bulk.median_radius, "bulk: median filter half-width in columns (default 1: 3x3)");
            floor_option = app.add_option("--floor", floor_z, "bulk: floor height in m (default: lowest sphere bottom)");
            app.add_option("--r0", input_opt.r0_override, "r_p0 in m (default: packing /parameters r0, else the mean radius)");
            app.add_option("--columns", columns, "comma-separated columns to keep in the CSVs");
            app.add_flag("--no-provenance-check", no_provenance_check, "accept a tess.h5 whose provenance does not name the packing");
        },
        [&] {
            if (packing_path == "-" && tess_path == "-")
                usage_error("packing and tess cannot both be read from stdin: save the packing with tee, e.g. "
                            "deposit ... -o - | tee packing.h5 | tessellate - -o - | localstats packing.h5 - -o local.h5");
            io::check_outputs({{"-o", output}, {"--profiles", profiles}, {"--particles-csv", particles}});
            opt.bulk.floor_given = floor_option->count() > 0;
            opt.bulk.floor_z = floor_z;
            input_opt.check_provenance = !no_provenance_check;
            stats::ColumnFilter filter;
            if (!columns.empty()) {
                std::stringstream ss(columns);
                for (std::string c; std::getline(ss, c, ',');) if (!c.empty()) filter.names.push_back(c);
            }

            // The input from stdin is read first: in `... | tee packing.h5 | tessellate - -o - |
            // localstats packing.h5 - ...` the file is complete once the stream has ended.
            std::optional<io::Tessellation> tess_first;
            if (tess_path == "-") tess_first = io::read_tessellation(tess_path);
            const io::Packing packing = io::read_packing(packing_path);
            io::warn_if_not_at_rest("localstats", packing.source, packing.parameters, packing.provenance);
            const io::Tessellation tess = tess_first ? std::move(*tess_first) : io::read_tessellation(tess_path);
            stats::CellInputInfo input_info;
            const stats::CellComplex cells = stats::read_cells(packing, tess, input_opt, input_info);
            const stats::LocalStats result = stats::compute_local_stats(cells, opt, tess.source);
            stats::check_columns(filter, result);

            const stats::LocalRecord record = stats::local_record(packing, tess, cells, input_info, opt, result, {bins, bin_mode});
            const auto& header = record.csv_header;

            // Every table is built before anything is written, so a failure leaves no partial outputs.
            std::optional<io::CsvWriter> profiles_table, particles_table;
            std::vector<std::pair<std::string, io::CsvWriter>> distribution_tables;
            if (!profiles.empty()) {
                profiles_table = stats::profiles_csv(result, bins, stats::parse_bin_mode(bin_mode), filter);
                profiles_table->meta(header);
            }
            if (!particles.empty()) {
                particles_table = stats::particles_csv(result, filter);
                particles_table->meta(header);
            }
            if (!distributions.empty()) {
                distribution_tables = stats::distribution_csvs(result, pdf_bins);
                for (auto& [stem, csv] : distribution_tables) csv.meta(header);
                std::error_code ec;
                std::filesystem::create_directories(distributions, ec);
                if (ec) io_error(distributions, "cannot create directory: " + ec.message());
            }
            stats::write_local_h5(cells, result, record.parameters, record.provenance, output);
            if (profiles_table) profiles_table->commit(profiles);
            if (particles_table) particles_table->commit(particles);
            for (auto& [stem, csv] : distribution_tables)
                csv.commit((std::filesystem::path(distributions) / ("pdf_" + stem + ".csv")).string());
        });
}
