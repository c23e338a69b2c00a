// Errors with a category that maps one-to-one onto the documented exit codes.
#pragma once
#include <stdexcept>
#include <string>

namespace sizetopo {

/// Exit codes shared by every tool (documented in docs/exit-codes.md and in each --help).
enum class ExitCode : int {
    ok = 0,
    internal = 1,     ///< a bug: an invariant of ours failed
    usage = 2,        ///< bad command line or parameters
    bad_data = 3,     ///< an input file is readable but its content is wrong
    io = 4,           ///< a file cannot be opened, read or written
    interrupted = 5,  ///< SIGINT/SIGTERM (a checkpoint may have been written)
};

/// The one exception type tools throw; `what()` is the single line printed to stderr.
class Error : public std::runtime_error {
public:
    Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ExitCode code() const { return code_; }
private:
    ExitCode code_;
};

/// Bad command line or parameter value.
[[noreturn]] inline void usage_error(const std::string& m) { throw Error(ExitCode::usage, m); }
/// Input content is wrong; `where` names the file (and dataset/column), `what` the problem.
[[noreturn]] inline void data_error(const std::string& where, const std::string& what) {
    throw Error(ExitCode::bad_data, where + ": " + what);
}
/// A file cannot be opened, read or written.
[[noreturn]] inline void io_error(const std::string& where, const std::string& what) {
    throw Error(ExitCode::io, where + ": " + what);
}
/// An internal invariant failed.
[[noreturn]] inline void internal_error(const std::string& m) { throw Error(ExitCode::internal, m); }

}  // namespace sizetopo
