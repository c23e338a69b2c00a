// Shared CLI: option groups, help footer, exception-to-exit-code mapping.
#include "cli/app.hpp"
#include <omp.h>
#include <algorithm>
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

namespace {
// Levenshtein distance (insertions, deletions, substitutions), for suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// The app's long option names (without dashes); hidden options (no group) are not suggested.
std::vector<std::string> option_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options()) {
        if (o->get_group().empty()) continue;
        for (const auto& n : o->get_lnames()) names.push_back(n);
    }
    return names;
}
}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& names) {
    std::string best;
    std::size_t best_distance = std::string::npos;
    for (const auto& n : names) {
        const std::size_t d = edit_distance(word, n);
        if (d < best_distance) { best_distance = d; best = n; }
    }
    // Only near misses: a third of the word's letters at most (one for short words).
    return best_distance <= std::max<std::size_t>(1, word.size() / 3) ? best : "";
}

static const char* exit_codes_text =
    "Exit codes: 0 ok, 1 internal error, 2 usage, 3 bad input data, 4 I/O error, 5 interrupted.\n"
    "'-' as a file name means stdin or stdout. Documentation: docs/ in the sizetopo sources.";

int run_tool(int argc, char** argv, const ToolInfo& info, unsigned common, CommonOptions& options,
             const std::function<void(CLI::App&)>& declare, const std::function<void()>& run) {
    set_invocation(info.name, argc, argv);
    CLI::App app{info.summary, info.name};
    app.footer("Examples:\n" + info.examples + "\n" + exit_codes_text);
    app.set_version_flag("--version", info.name + " (sizetopo) " + version_string());
    app.set_config("--config", "", "read options from a TOML/INI file: key = value per line, keys are the long options without -- (command line wins; docs/formats.md)");
    app.allow_config_extras(CLI::config_extras_mode::error);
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
    } catch (const CLI::ConfigError& e) {
        // "INI was not able to parse KEY": an unknown key (config_extras_mode::error).
        const std::string what = e.what(), prefix = "INI was not able to parse ";
        const std::string file = app.get_config_ptr() ? app.get_config_ptr()->as<std::string>() : "";
        if (what.rfind(prefix, 0) == 0) {
            const std::string key = what.substr(prefix.size());
            std::string near = closest_name(key, option_names(app));
            std::replace(near.begin(), near.end(), '_', '-');
            std::cerr << info.name << ": --config " << file << ": unknown key '" << key << "'"
                      << (near.empty() ? std::string(" (see --help for the options)") : " (did you mean '" + near + "'?)") << "\n";
        } else {
            std::cerr << info.name << ": --config " << file << ": " << what << "\n";
        }
        return int(ExitCode::usage);
    } catch (const CLI::ExtrasError& e) {
        // Unknown options: name each with its nearest valid option.
        std::string hints;
        for (const auto& arg : app.remaining()) {
            if (arg.size() < 2 || arg[0] != '-') continue;
            const std::string word = arg.substr(arg.find_first_not_of('-'));
            const std::string bare = word.substr(0, word.find('='));
            const std::string near = closest_name(bare, option_names(app));
            hints += (hints.empty() ? "" : "; ") + std::string("unknown option ") + arg +
                     (near.empty() ? std::string() : " (did you mean --" + near + "?)");
        }
        std::cerr << info.name << ": " << (hints.empty() ? std::string(e.what()) : hints) << " (see --help)\n";
        return int(ExitCode::usage);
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

void add_contact_precision_option(CLI::App& app, io::ContactPrecision& precision, const std::string& group) {
    auto* option = app.add_option_function<std::string>(
           "--contact-precision",
           [&precision](const std::string& name) {
               precision = name == "single" ? io::ContactPrecision::single_precision : io::ContactPrecision::double_precision;
           },
           "how the packing stores the contacts' overlap, contact radius, forces and torque: double (default) "
           "or single (float32, relative rounding 6e-8, about half their bytes; positions and radii stay double)")
        ->check(CLI::IsMember({"double", "single"}));
    if (!group.empty()) option->group(group);  // CLI11 hides an option whose group is ""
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
