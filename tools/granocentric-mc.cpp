// granocentric-mc: Monte Carlo of the modified granocentric model (lib/model; docs/granocentric-mc.md).
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "cli/app.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/signals.hpp"
#include "io/csv.hpp"
#include "io/output_file.hpp"
#include "io/size_table.hpp"
#include "model/mc_output.hpp"
#include "model/params_row.hpp"
#include "model/presets.hpp"

using namespace sizetopo;
using namespace sizetopo::model;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    ModelChoices choices;
    RunSettings run;
    std::string distribution, omega_star, gap, r_range, include_next, redistribute, gap_scaling,
        flagged = "exclude-volume", output, profiles, summary;
    double sigma = 0, p_c = 0, r_min = 0, r_max = INFINITY, neighbour_bias = 0;
    int z_min = 0, bins = 0, max_neighbours = 0;
    CLI::Option *o_sigma, *o_pc, *o_bias, *o_zmin, *o_zmin_old, *o_rmin, *o_rmax, *o_max_neighbours;
    const cli::ToolInfo info{
        "granocentric-mc",
        "Monte Carlo of the modified granocentric model (Liu, Chen, Wu & Li, arXiv:1805.12391, steps (i)-(vii), "
        "Eqs. 4-7 with the corrected Eq. 6): builds N local cells from the size distribution, the solid-angle "
        "limit Omega*, the contact probability p_c, z_min forced contacts and the gap law of d_s, and writes the "
        "PDFs of n_b, Z, phi_local, Omega_tot and V_c (mc.h5), the size profiles in the columns of localstats' "
        "profiles.csv, and a one-row summary. Lengths are in units of the mean radius r_p0; --omega-star is in "
        "units of pi (append 'sr' for steradians). Precedence: explicit options > --params row > --preset > defaults "
        "(the ad12 values, monodisperse). Cells whose cone passes the interface's asymptote are flagged and counted "
        "(--flagged). Results are identical for a given seed whatever --threads. With no output option the summary "
        "goes to stdout.",
        "  granocentric-mc --preset ad12 --distribution lognormal --sigma 0.4 --cells 1e6 --summary -\n"
        "  granocentric-mc --preset non-adhesive --distribution gaussian --sigma 0.2 -o mc.h5 --profiles mc_profiles.csv\n"
        "  granocentric-mc --omega-star 2.6 --pc 0.33 --z-min 2 --gap rayleigh:1.1 --distribution lognormal --sigma 0.3\n"
        "  granocentric-mc --params params.csv --row ad=12,sigma=0.4,distribution=lognormal --profiles -\n"
        "  granocentric-mc --preset ad12 --gap hist:ds_pdf.csv --cells 1e5 --per-cell -o mc.h5\n"
        "  granocentric-mc --params params.csv --row ad=12,sigma=0.4,distribution=gaussian --measured --gap hist:gaps/gaussian_sigma0.4_ad12.csv\n"
        "  granocentric-mc --params params.csv --row ad=0,sigma=0.2,distribution=gaussian --paper-values -o mc_paper.h5"};
    std::string cells_text = "1000000";
    bool per_cell = false;
    return cli::run_tool(argc, argv, info, cli::seed | cli::threads | cli::progress, common,
        [&](CLI::App& app) {
            // An option given twice: the last one wins, so that later options override earlier
            // ones (the pipeline's VARIANT_OPTS follow its MC_OPTS).
            app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
            app.add_option("--preset", choices.preset, "ad12 (Omega*=2.2pi, p_c=0.3, z_min=2, rayleigh:1.28) or non-adhesive (3.2pi, 0.41, z_min=0, uniform:1)");
            app.add_option("--distribution", distribution, "size distribution: mono (default), gaussian, lognormal (moment-matched), uniform, bimodal[:RATIO,FRACTION], table:FILE (docs/size-distributions.md)");
            o_sigma = app.add_option("--sigma", sigma, "relative standard deviation sigma_r/r_p0 (default 0)");
            o_rmin = app.add_option("--r-min", r_min, "truncate radii to r > R_MIN (rejection; default 0)");
            o_rmax = app.add_option("--r-max", r_max, "truncate radii to r < R_MAX (default inf)");
            app.add_option("--omega-star", omega_star, "solid-angle limit Omega*_tot in units of pi, in (0, 4]; suffix sr for steradians");
            o_pc = app.add_option("--pc", p_c, "contact probability p_c of each non-forced potential neighbour, in [0, 1]");
            o_zmin = app.add_option("--z-min", z_min, "first K potential neighbours forced to contact (default 2; 0 for non-adhesive/jammed)");
            o_zmin_old = app.add_option("--zmin", z_min, "the old spelling of --z-min")->group("");
            app.add_option("--gap", gap, "gap law of d_s/r_p0: rayleigh:SCALE | rayleigh-mean:MEAN | uniform:MAX | hist:FILE");
            app.add_option("--params", choices.params_file, "params.csv from fitparams: take distribution, sigma, Omega*, p_c, gap, z_min (its z_min column, else 2 if ad > 0.48, else 0) from a row");
            app.add_option("--row", choices.row_key, "row of --params: 0-based number or COLUMN=VALUE,... (e.g. ad=12,sigma=0.4,distribution=lognormal)");
            app.add_option("--pc-column", choices.pc_column, "column of --params holding p_c (default p_c_model if present, else p_c)");
            app.add_flag("--measured", choices.measured, "with --params: the measured-ingredient variant, also taking the row's neighbour_bias (as --neighbour-bias), z_min_measured (--z-min) and p_c_measured (--pc); explicit options still win (docs/model.md)");
            app.add_flag("--paper-values", choices.paper_values, "with --params: the row's case (distribution, sigma, Ad) with the paper's own values at that Ad, those of --preset ad12 at Ad = 12 and of --preset non-adhesive at Ad = 0 (no other Ad: the paper gives none); explicit options still win");
            app.add_option("--cells", cells_text, "number of cells (default 1e6)");
            o_max_neighbours = app.add_option("--max-neighbours", max_neighbours, "the paper's m: at most M potential neighbours, saturated cells counted (default 0: unlimited)");
            app.add_option("--include-next", include_next, "step (v), the neighbour that crosses Omega*: random (default, Bernoulli 1/2 per cell), never, always");
            app.add_option("--redistribute", redistribute, "step (vi), 4pi - Omega_tot: proportional (default, the paper), equal, none, occlusion (nearer caps shadow farther ones; our variant)");
            o_bias = app.add_option("--neighbour-bias", neighbour_bias, "step (i) for the neighbours: 0 (default, the paper) draws them from the size law P(r); K > 0 from (1 + K(r - 1)) P(r), the law of a neighbour when n_b(r) is linear (docs/model.md)");
            app.add_option("--gap-scaling", gap_scaling, "d_s absolute in r_p0 (absolute, default) or times (r_c + r_p)/2 (pair)");
            app.add_option("--flagged", flagged, "cells past the asymptote: exclude-volume (default: kept in n_b, Z, Omega) or exclude-all");
            app.add_option("--bins", bins, "number of equal-width size bins of the profiles (default: width 0.1)");
            app.add_option("--r-range", r_range, "LO,HI: range of r/r_p0 of the profiles (default: 0.1%-99.9% quantiles, to 0.1)");
            app.add_flag("--per-cell", per_cell, "also store every cell in mc.h5 /cells (memory grows with --cells)");
            app.add_option("-o,--output", output, "mc.h5 (or - for stdout)");
            app.add_option("--profiles", profiles, "size profiles CSV (or -)");
            app.add_option("--summary", summary, "one-row summary CSV (or -)");
        },
        [&] {
            io::Provenance prov;
            auto given = [](const std::string& text) { return text.empty() ? std::nullopt : std::optional(text); };
            choices.distribution = given(distribution);
            choices.omega_star = given(omega_star);
            choices.gap = given(gap);
            choices.include_next = given(include_next);
            choices.redistribute = given(redistribute);
            choices.gap_scaling = given(gap_scaling);
            if (o_sigma->count()) choices.sigma = sigma;
            if (o_rmin->count()) choices.r_min = r_min;
            if (o_rmax->count()) choices.r_max = r_max;
            if (o_pc->count()) choices.p_c = p_c;
            if (o_bias->count()) choices.neighbour_bias = neighbour_bias;
            if (o_zmin->count() || o_zmin_old->count()) choices.z_min = z_min;
            if (o_max_neighbours->count()) choices.max_neighbours = max_neighbours;
            const ModelParams p = resolve_model_params(choices, prov);
            double cells;
            if (!io::parse_number(cells_text, cells) || !(cells >= 1) || cells != std::floor(cells) || cells > 1e15)
                usage_error("--cells: expected a whole number >= 1 (e.g. 1000000 or 1e6), got '" + cells_text + "'");
            const Granocentric model(p);  // validates the parameters and builds the gap law
            // the measured d_s PDF and its chain (a PDF piped on stdin was consumed by the gap law)
            if (p.gap.rfind("hist:", 0) == 0 && p.gap != "hist:-") prov.input(io::read_csv(p.gap.substr(5)));

            run.cells = std::uint64_t(cells);
            run.seed = common.seed;
            run.threads = common.thread_count();
            run.keep_cells = per_cell;
            run.flagged = parse_flagged_policy(flagged);
            run.binning = default_binning(p.sizes, bins);
            if (!r_range.empty()) {
                const auto range = cli::parse_list(r_range, "--r-range");
                if (range.size() != 2) usage_error("--r-range: expected LO,HI");
                run.binning.lo = range[0];
                run.binning.hi = range[1];
                if (bins == 0) run.binning.bins = std::max(1, int(std::lround((range[1] - range[0]) * 10)));
            }
            run.binning.validate();
            if (per_cell && output.empty()) usage_error("--per-cell needs -o mc.h5");
            if (output.empty() && profiles.empty() && summary.empty()) summary = "-";
            io::check_outputs({{"-o", output}, {"--profiles", profiles}, {"--summary", summary}});
            record_parameters(prov, p, run);

            Progress progress("granocentric-mc", double(run.cells), common.progress_mode());
            run.on_progress = [&](std::uint64_t done) { progress.update(double(done)); };
            signals::set_cooperative(true);
            run.should_stop = [] { return signals::interrupted(); };
            const RunResult result = run_monte_carlo(model, run);
            if (result.interrupted) throw Error(ExitCode::interrupted, "interrupted; no output written");
            progress.finish();

            if (!output.empty()) write_mc_h5(output, p, run, result, prov);
            if (!profiles.empty()) profiles_csv(result.stats, prov).commit(profiles);
            if (!summary.empty()) summary_csv(result.stats, prov).commit(summary);
            if (!common.quiet)
                std::fprintf(stderr, "granocentric-mc: %llu cells in %.2f s (%.3g cells/s, %d threads); <phi_local> %.4f, phi_global %.4f, flagged %.3g%%\n",
                             (unsigned long long)result.stats.cells, result.seconds, double(result.stats.cells) / result.seconds,
                             run.threads, result.stats.phi.mean(), result.stats.phi_global(), 100 * result.stats.flagged_fraction());
        });
}
