// The command-line layer every tool shares: common options, help text with examples and exit
// codes, error-to-exit-code mapping. A tool's main() is: declare options, call run_tool().
#pragma once
#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>
#include "core/progress.hpp"
#include "io/packing.hpp"

namespace sizetopo::cli {

/// Options shared by the tools; which of them a tool offers is chosen by `Common` flags.
struct CommonOptions {
    std::uint64_t seed = 1;
    bool seed_given = false;
    int threads = 0;             ///< 0: all cores
    std::string progress = "auto";
    bool quiet = false;
    /// The progress mode after --quiet.
    ProgressMode progress_mode() const;
    /// Threads to use (resolves 0 to the number of cores).
    int thread_count() const;
};

enum Common : unsigned { seed = 1, threads = 2, progress = 4 };

/// What --help says about a tool.
struct ToolInfo {
    std::string name;
    std::string summary;   ///< one paragraph
    std::string examples;  ///< lines of shell examples
};

/// Builds the app, adds the shared options (--version, --config always; seed/threads/progress as
/// asked), lets `declare` add the tool's own, parses, and runs `run`. Returns the exit code:
/// 0 ok, 1 internal, 2 usage, 3 bad input data, 4 I/O, 5 interrupted (sizetopo::ExitCode).
int run_tool(int argc, char** argv, const ToolInfo& info, unsigned common, CommonOptions& options,
             const std::function<void(CLI::App&)>& declare, const std::function<void()>& run);

/// The name in `names` nearest to `word` by edit distance, if it is a near miss (at most a third
/// of its letters, or one, differ); "" otherwise. For "did you mean" suggestions.
std::string closest_name(const std::string& word, const std::vector<std::string>& names);

/// --contact-precision double|single: how a written packing stores its per-contact quantities
/// (io::ContactPrecision; deposit and convert).
void add_contact_precision_option(CLI::App& app, io::ContactPrecision& precision, const std::string& group = "");

/// Parses "a,b,c" into doubles (usage error naming `option` otherwise).
std::vector<double> parse_list(const std::string& text, const std::string& option);

}  // namespace sizetopo::cli
