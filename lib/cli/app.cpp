// Shared CLI: option groups, help footer, exception-to-exit-code mapping.
#include "cli/app.hpp"
#include <omp.h>
#include <iostream>
#include <sstream>
#include "core/error.hpp"
#include "core/invocation.hpp"
#include "core/signals.hpp"
#include "core/version.hpp"
#include "io/csv.hpp"
#include "io/h5.hpp"

namespace sizetopo::cli {

ProgressMode CommonOptions::progress_mode() const { return quiet ? ProgressMode::none : parse_progress_mode(progress); }
int CommonOptions::thread_count() const { return threads > 0 ? threads : omp_get_num_procs(); }

static const char* exit_codes_text =
    "Exit codes: 0 ok, 1 internal error, 2 usage, 3 bad input data, 4 I/O error, 5 interrupted.\n"
    "'-' as a file name means stdin or stdout. Documentation: docs/ in the sizetopo sources.";

int run_tool(int argc, char** argv, const ToolInfo& info, unsigned common, CommonOptions& options,
             const std::function<void(CLI::App&)>& declare, const std::function<void()>& run) {
    set_invocation(info.name, argc, argv);
    CLI::App app{info.summary, info.name};
    app.footer("Examples:\n" + info.examples + "\n" + exit_codes_text);
    app.set_version_flag("--version", info.name + " (sizetopo) " + version_string());
    app.set_config("--config", "", "read options from a TOML/INI file (command line wins)");
    app.get_formatter()->column_width(34);
    if (common & seed) app.add_option("--seed", options.seed, "random seed (streams derived per block/particle)")->each([&](const std::string&) { options.seed_given = true; });
    if (common & threads) app.add_option("--threads", options.threads, "OpenMP threads (0: all cores); results do not depend on it")->check(CLI::NonNegativeNumber);
    if (common & progress) {
        app.add_option("--progress", options.progress, "progress on stderr: auto, bar, log or none")->check(CLI::IsMember({"auto", "bar", "log", "none"}));
        app.add_flag("-q,--quiet", options.quiet, "no progress or summaries on stderr");
    }
    try {
        declare(app);
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << info.name << ": " << e.what() << " (see --help)\n";
        return int(ExitCode::usage);
    }
    signals::install();
    io::silence_hdf5_errors();
    if (common & threads) omp_set_num_threads(options.thread_count());
    try {
        run();
    } catch (const Error& e) {
        std::cerr << info.name << ": " << e.what() << "\n";
        return int(e.code());
    } catch (const std::bad_alloc&) {
        std::cerr << info.name << ": out of memory\n";
        return int(ExitCode::internal);
    } catch (const std::exception& e) {
        std::cerr << info.name << ": internal error: " << e.what() << "\n";
        return int(ExitCode::internal);
    }
    if (signals::interrupted()) return int(ExitCode::interrupted);
    return 0;
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
    std::vector<double> out;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ',')) {
        double v;
        if (!io::parse_number(item, v)) usage_error(option + ": '" + item + "' is not a number");
        out.push_back(v);
    }
    if (out.empty()) usage_error(option + ": empty list");
    return out;
}

}  // namespace sizetopo::cli
