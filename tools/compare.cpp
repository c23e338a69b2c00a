// compare: DEM local statistics against granocentric-model runs — agreement table, figures, report.
#include "cli/app.hpp"
#include "compare/study.hpp"

using namespace sizetopo;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    compare::CompareOptions opt;
    const cli::ToolInfo info{
        "compare",
        "Compares the DEM cases (local.h5 from localstats, pooled over the seeds of each case: size distribution, "
        "sigma, Ad) with granocentric-mc runs (mc.h5): Kolmogorov-Smirnov and Wasserstein-1 distances between the "
        "phi_local, n_b and Z_local distributions, size-profile errors weighted by the DEM standard errors, global phi "
        "and mean Z; draws the paper's figures (gnuplot, PNG and SVG) and writes a Markdown report. A model run is "
        "matched to a case by the Ad of its params.csv row (the case_ad it records, else its --row ad=...) and its "
        "distribution and sigma; a mismatch is warned about and labelled in the table.",
        "  compare --dem runs/*/*/*/*/local.h5 --model runs/mc/*.h5 -o agreement.csv\n"
        "  compare --dem a/local.h5 b/local.h5 --model mc.h5 --params params.csv --laws laws.csv \\\n"
        "          --figures figs --report report.md --packing a/packing.h5 -o agreement.csv"};
    return cli::run_tool(argc, argv, info, 0, common,
        [&](CLI::App& app) {
            app.add_option("--dem", opt.dem, "local.h5 files (any runs of any cases)")->required();
            app.add_option("--model", opt.model, "mc.h5 files from granocentric-mc")->required();
            app.add_option("--variant", opt.variant, "mc.h5 files of a model variant (granocentric-mc --measured), drawn and tabled beside the paper's model");
            app.add_option("--paper-values", opt.paper_values, "mc.h5 files of the paper's model at the paper's own values (granocentric-mc --paper-values, at Ad = 12 and non-adhesive), tabled beside it and tested on the paper's claims of the model");
            app.add_option("--params", opt.params, "params.csv from fitparams (Fig. 5b, 5d, 6 and the report)");
            app.add_option("--laws", opt.laws, "laws.csv from fitparams (law lines of Fig. 5b, 5d)");
            app.add_option("--packing", opt.packing, "a packing.h5 for Fig. 1a");
            app.add_option("-o,--output", opt.output, "agreement table CSV (or - for stdout)");
            app.add_option("--figures", opt.figures, "directory for the figures (PNG and SVG)");
            app.add_option("--report", opt.report, "Markdown report");
            app.add_option("--claims", opt.claims, "the paper's claims tested on the data, as CSV");
            app.add_flag("--allow-unfinished", opt.allow_unfinished, "use DEM runs whose packing is not at rest (refused otherwise); the report is marked a pipeline check");
            app.add_flag("--allow-duplicates", opt.allow_duplicates, "pool DEM runs measured on the same packing (refused otherwise)");
            app.add_option("--bin-width", opt.bin_width, "width of the DEM size bins in r/r_p0 (default 0.1)")->check(CLI::PositiveNumber);
        },
        [&] { compare::run_compare(opt); });
}
