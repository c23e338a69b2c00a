// Atomic outputs: bytes go to a temporary beside the target and are renamed into place on
// success, so Make never sees half a file; "-" means stdout.
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sizetopo::io {

/// Writes `bytes` to `target` atomically (temporary NAME.tmp.PID, then rename), or to stdout for "-".
/// The temporary is removed on error and on SIGINT/SIGTERM. Throws an I/O error naming the target.
void write_output(const std::string& target, std::string_view bytes);
/// A file written piece by piece, atomically: the pieces go to NAME.tmp.PID, commit() renames it
/// into place; without commit() (an error, a signal) the temporary is removed. "-" is stdout.
class OutputStream {
public:
    explicit OutputStream(const std::string& target);
    OutputStream(const OutputStream&) = delete;
    OutputStream& operator=(const OutputStream&) = delete;
    ~OutputStream();
    void write(std::string_view bytes);
    void commit();
private:
    std::string target_, temporary_;
    int fd_ = -1;
};
/// Fails early (before any expensive work) when `target`'s directory does not exist or is not writable.
void check_writable(const std::string& target);
/// A tool's outputs, each (option, target) with "" for one not asked for: at most one may be "-"
/// (a usage error naming the options that can be), and every file target must be writable
/// (check_writable). Call before any expensive work.
void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);
/// Reads a whole input file, or stdin for "-". Throws an I/O error naming the file.
std::string read_input(const std::string& path);
/// `target` with its extension replaced (e.g. packing.h5 -> packing.xmf).
std::string replace_extension(const std::string& target, const std::string& extension);

}  // namespace sizetopo::io
