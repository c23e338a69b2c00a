// compare's inputs and its sequence: read, pool, match, agree, draw, report.
#include "compare/study.hpp"
#include <filesystem>
#include <set>
#include "compare/claims.hpp"
#include "compare/figures.hpp"
#include "compare/report.hpp"
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/output_file.hpp"
#include "io/run_checks.hpp"

namespace sizetopo::compare {

Study load_study(const CompareOptions& opt) {
    if (opt.dem.empty()) usage_error("--dem: give at least one local.h5");
    if (opt.model.empty()) usage_error("--model: give at least one mc.h5");
    Study s;
    s.options = opt;
    std::vector<DemCase> runs;
    std::vector<io::RunRecord> records;
    for (auto& p : opt.dem) {
        const io::H5In in = io::H5In::open(p);
        runs.push_back(read_dem_run(in));
        s.runs.push_back(run_stats(in, runs.back()));
        records.push_back(io::run_record(in));
        s.provenance.input(in);
    }
    // Unfinished packings and the same packing twice are refused unless allowed (io/run_checks).
    s.unfinished = io::check_runs("compare", records, {opt.allow_unfinished, opt.allow_duplicates});
    const auto read_models = [&](const std::vector<std::string>& paths, std::vector<ModelCase>& into) {
        for (auto& p : paths) {
            const io::H5In in = io::H5In::open(p);
            into.push_back(read_model(in));
            s.provenance.input(in);
        }
    };
    read_models(opt.model, s.models);
    read_models(opt.variant, s.variants);
    read_models(opt.paper_values, s.paper_models);
    if (!opt.params.empty()) {
        s.params = io::read_csv(opt.params);
        s.provenance.input(*s.params);
    }
    if (!opt.laws.empty()) {
        s.laws = io::read_csv(opt.laws);
        s.provenance.input(*s.laws);
    }
    s.provenance.param("bin_width", opt.bin_width);
    s.cases = pool_by_case(std::move(runs));
    return s;
}

std::string variant_name(const Study& s) {
    std::set<std::string> steps;
    for (const ModelCase& v : s.variants) steps.insert(v.redistribution);
    std::string name = "measured ingredients";
    if (steps.size() == 1 && *steps.begin() != "proportional") name += " and " + *steps.begin() + " shares";
    else if (steps.size() > 1) name += " (several redistributions)";
    return name;
}

std::string unfinished_note(const Study& s) {
    return std::to_string(s.unfinished) + " of " + std::to_string(s.runs.size()) + " DEM runs not at rest";
}

void run_compare(const CompareOptions& opt) {
    io::check_writable(opt.output);
    if (!opt.report.empty()) io::check_writable(opt.report);
    if (!opt.claims.empty()) io::check_writable(opt.claims);
    Study s = load_study(opt);
    compute_agreement(s);
    const io::CsvWriter table = agreement_table(s);
    std::vector<DrawnFigure> figures;
    if (!opt.figures.empty()) {
        std::filesystem::create_directories(opt.figures);
        figures = draw_figures(s, opt.figures);
    }
    table.commit(opt.output);
    if (!opt.claims.empty()) claims_csv(s, evaluate_claims(s)).commit(opt.claims);
    if (!opt.report.empty()) io::write_output(opt.report, report_markdown(s, figures));
}

}  // namespace sizetopo::compare
