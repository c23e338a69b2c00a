// Storage for the invocation record.
#include "core/invocation.hpp"

#include <chrono>

namespace sizetopo {
namespace {
std::string tool_name = "unknown";
std::string command_line;
std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

std::string shell_quote(const std::string& a) {
    if (!a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=:,+@%") == std::string::npos)
        return a;
    std::string q = "'";
    for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
}  // namespace

void set_invocation(const std::string& tool, int argc, char** argv) {
    tool_name = tool;
    started = std::chrono::steady_clock::now();
    command_line.clear();
    for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + shell_quote(argv[i]);
}
const std::string& invocation_tool() { return tool_name; }
const std::string& invocation_command_line() { return command_line; }
double invocation_seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(); }

}  // namespace sizetopo
