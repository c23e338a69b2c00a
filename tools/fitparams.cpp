// fitparams: the modified granocentric model's parameters (<Omega_tot>, p_c, the d_s law) from many runs' local.h5, and their laws in Ad.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include "cli/app.hpp"
#include "core/error.hpp"
#include "fit/params_output.hpp"
#include "fit/run_input.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"
#include "io/provenance.hpp"
#include "io/run_checks.hpp"

using namespace sizetopo;

int main(int argc, char** argv) {
    cli::CommonOptions common;
    std::vector<std::string> inputs;
    std::string output, laws_path, runs_path, gaps_dir, sem = "auto", z_min = "auto", nonadhesive = "1e-5";
    bool unweighted = false, absolute_sigma = false;
    io::RunChecks checks;
    fit::GroupFitOptions opt;
    const cli::ToolInfo info{
        "fitparams",
        "Fits the modified granocentric model's parameters from localstats outputs: per group of runs with the same "
        "(Ad, sigma, distribution), the mean total solid angle <Omega_tot> with its standard error (across runs when "
        "there are several, else across particles), the contact probability p_c in both readings (pooled sum Z / sum n_b, "
        "and the model's Bernoulli probability (<Z> - z_min)/(<n_b> - z_min), which is the p_c column), and the gap law "
        "(maximum-likelihood Rayleigh scale and uniform upper bound with exact confidence intervals and KS distances; "
        "the smaller KS distance is chosen). With --laws, fits a + b exp(c x) with x = Ad and x = log10 Ad to <Omega_tot> "
        "and p_c by weighted Levenberg-Marquardt (paper Fig. 5b, 5d).",
        "  fitparams runs/*/local.h5 -o params.csv\n"
        "  fitparams runs/*/*/*/seed*/local.h5 -o params.csv --laws laws.csv --sem runs\n"
        "  fitparams a.h5 b.h5 -o - --ds-law rayleigh --z-min 2\n"
        "  granocentric-mc --params params.csv --row ad=12,sigma=0.4,distribution=lognormal ..."};
    return cli::run_tool(argc, argv, info, 0, common,
        [&](CLI::App& app) {
            app.add_option("inputs", inputs, "local.h5 files written by localstats (one may be -)")->required();
            app.add_option("-o,--output", output, "params.csv, one row per group (- for stdout)")->required();
            app.add_option("--laws", laws_path, "laws.csv: exponential laws of <Omega_tot>(Ad) and p_c(Ad)");
            app.add_option("--gap-histograms", gaps_dir, "directory: each group's pooled gaps d_s/r_p0 as DIR/<case>.csv (e.g. gaussian_sigma0.4_ad12.csv; bins of 0.02), for granocentric-mc --gap hist:FILE");
            app.add_option("--runs", runs_path, "per-run parameters, same columns plus source and seed");
            app.add_option("--sem", sem, "standard error of group means: auto (runs if >= 2, else particles), particles, runs");
            app.add_option("--z-min", z_min, "forced contacts of the model for the Bernoulli p_c: auto (2 if Ad > 0.48, else 0) or N");
            app.add_option("--ds-law", opt.ds_law, "force the gap law (rayleigh or uniform) instead of the smaller KS distance");
            app.add_option("--confidence", opt.confidence, "level of the gap-law intervals (default 0.95)")->check(CLI::Range(0.5, 0.9999));
            app.add_option("--nonadhesive-ad", nonadhesive, "Ad at which non-adhesive runs (Ad = 0) enter the laws: a number (default 1e-5, the paper's) or omit");
            app.add_flag("--unweighted", unweighted, "fit the laws with equal weights");
            app.add_flag("--allow-unfinished", checks.allow_unfinished, "use packings not at rest (at_rest = false; refused otherwise); the outputs say how many");
            app.add_flag("--allow-duplicates", checks.allow_duplicates, "pool inputs measured on the same packing (same SHA-256; refused otherwise)");
            app.add_flag("--absolute-sigma", absolute_sigma, "treat the standard errors as absolute (no chi2/dof scaling of the law uncertainties)");
        },
        [&] {
            if (std::count(inputs.begin(), inputs.end(), "-") > 1) usage_error("only one input can be - (stdin)");
            io::check_outputs({{"-o", output}, {"--laws", laws_path}, {"--runs", runs_path}});
            opt.spread = fit::parse_spread_kind(sem);
            if (z_min != "auto") {
                double v;
                if (!io::parse_number(z_min, v) || v < 0 || v != int(v)) usage_error("--z-min must be auto or a non-negative integer, not '" + z_min + "'");
                opt.z_min = int(v);
            }
            if (!opt.ds_law.empty()) fit::distribution_law(opt.ds_law);
            fit::LawOptions law_opt;
            law_opt.weighted = !unweighted;
            law_opt.absolute_sigma = absolute_sigma;
            if (nonadhesive == "omit") law_opt.include_nonadhesive = false;
            else if (!io::parse_number(nonadhesive, law_opt.nonadhesive_ad) || !(law_opt.nonadhesive_ad > 0))
                usage_error("--nonadhesive-ad must be a positive number or omit, not '" + nonadhesive + "'");

            io::Provenance provenance;
            provenance.param("sem", sem);
            provenance.param("z_min", z_min);
            provenance.param("ds_law", opt.ds_law.empty() ? "auto" : opt.ds_law);
            provenance.param("confidence", opt.confidence);
            provenance.param("nonadhesive_ad", nonadhesive);
            provenance.param("weighted", unweighted ? "no" : "yes");
            std::vector<fit::RunSample> runs;
            std::vector<io::RunRecord> records;
            for (const auto& path : inputs) {
                const io::H5In in = io::H5In::open(path);
                runs.push_back(fit::read_run_sample(in));
                records.push_back(io::run_record(in));
            }
            const int unfinished = io::check_runs("fitparams", records, checks);
            provenance.param("allow_unfinished", checks.allow_unfinished ? "yes" : "no");
            provenance.param("allow_duplicates", checks.allow_duplicates ? "yes" : "no");
            const auto order = fit::run_order(runs);  // not command-line order: outputs do not depend on it
            for (auto i : order) provenance.input(runs[i].source, runs[i].identity, {});

            const auto groups = fit::fit_groups(runs, opt);
            for (const auto& g : groups) fit::check_group_bounds(g, "group " + g.key());
            auto header = provenance.csv_metadata();
            header.emplace_back("p_c_definition", "p_c = p_c_bernoulli = (<Z> - z_min)/(<n_b> - z_min), the model's per-neighbour contact probability; p_c_pooled = sum Z / sum n_b");
            header.emplace_back("units", "omega in sr; ds_scale and ds_* in units of r_p0");
            // The runs not at rest (io::check_runs): 0, or a pipeline check rather than results.
            header.emplace_back("unfinished_runs", std::to_string(unfinished) + " of " + std::to_string(runs.size()) +
                                                       (unfinished ? " packings not at rest (--allow-unfinished): a pipeline check, not results" : " packings not at rest"));
            // Everything is computed before anything is written: a failing law fit leaves no partial outputs.
            auto params = fit::params_csv(groups);
            params.meta(header);
            std::optional<io::CsvWriter> runs_csv, laws_csv;
            if (!runs_path.empty()) {
                const auto per_run = fit::fit_each_run(runs, order, opt);
                std::vector<std::vector<std::string>> extra;
                for (auto i : order) extra.push_back({runs[i].source, std::to_string(runs[i].seed)});
                runs_csv = fit::params_csv(per_run, {"source", "seed"}, extra);
                runs_csv->meta(header);
            }
            // The per-group tables never depend on the laws: they are written first, and a failing
            // law fit then reports its error (exit 3) without taking them with it.
            params.commit(output);
            if (runs_csv) runs_csv->commit(runs_path);
            if (!gaps_dir.empty()) {
                std::error_code ec;
                std::filesystem::create_directories(gaps_dir, ec);
                if (ec) io_error(gaps_dir, "cannot create the directory (" + ec.message() + ")");
                for (const auto& g : groups) {
                    auto h = fit::gap_histogram_csv(g);
                    h.meta(provenance.csv_metadata());
                    h.commit(gaps_dir + "/" + fit::case_id(g.distribution, g.sigma, g.ad) + ".csv");
                }
            }
            if (!laws_path.empty()) {
                std::vector<fit::LawRow> laws;
                try {
                    laws = fit::fit_laws(groups, law_opt);
                } catch (const Error& e) {
                    throw Error(e.code(), std::string(e.what()) + " (" + output + " written; no " + laws_path + ")");
                }
                for (const auto& l : laws) {
                    const std::string name = "law " + l.quantity + "(Ad) " + l.form->name() + " over " + l.subset;
                    if (l.fit.dof == 0)
                        std::cerr << "fitparams: warning: " << name << ": 3 points for 3 coefficients (dof 0): an exact "
                                     "interpolation, no uncertainties (nan in " << laws_path << ")\n";
                    if (!l.in_bounds)
                        std::cerr << "fitparams: warning: " << name << " leaves its physical bounds within its data "
                                     "(in_bounds = no in " << laws_path << ")\n";
                }
                laws_csv = fit::laws_csv(laws);
                laws_csv->meta(header);
                laws_csv->meta("nonadhesive_ad", nonadhesive);
                laws_csv->commit(laws_path);
            }
        });
}
