// Atomic outputs: bytes go to a temporary beside the target and are renamed into place on
// success, so Make never sees half a file; "-" means stdout.
#pragma once
#include <string>
#include <string_view>

namespace sizetopo::io {

/// Writes `bytes` to `target` atomically (temporary NAME.tmp.PID, then rename), or to stdout for "-".
/// The temporary is removed on error and on SIGINT/SIGTERM. Throws an I/O error naming the target.
void write_output(const std::string& target, std::string_view bytes);
/// Fails early (before any expensive work) when `target`'s directory does not exist or is not writable.
void check_writable(const std::string& target);
/// Reads a whole input file, or stdin for "-". Throws an I/O error naming the file.
std::string read_input(const std::string& path);
/// `target` with its extension replaced (e.g. packing.h5 -> packing.xmf).
std::string replace_extension(const std::string& target, const std::string& extension);

}  // namespace sizetopo::io
