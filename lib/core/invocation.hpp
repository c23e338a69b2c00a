// The running tool's name and command line, recorded once by the CLI layer and read by provenance.
#pragma once
#include <string>

namespace sizetopo {

/// Records argv (called by cli::run_tool before anything else).
void set_invocation(const std::string& tool, int argc, char** argv);
/// The tool's name ("unknown" before set_invocation).
const std::string& invocation_tool();
/// The full command line, arguments shell-quoted where needed.
const std::string& invocation_command_line();
/// Wall-clock seconds since set_invocation (since the program started when it was not called).
double invocation_seconds();

}  // namespace sizetopo
