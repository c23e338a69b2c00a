// SIGINT/SIGTERM handling shared by all tools: temporary outputs are removed, and long runs
// can poll for a graceful stop (write a checkpoint, exit with code 5).
#pragma once
#include <string>

namespace sizetopo::signals {

/// Installs the handlers (idempotent). Until a long run calls set_cooperative(true), a signal
/// removes every registered temporary file and exits with code 5 at once.
void install();
/// With cooperative mode on, the first signal only raises the flag polled by interrupted();
/// a second signal still cleans up and exits at once.
void set_cooperative(bool on);
/// True once SIGINT or SIGTERM has arrived.
bool interrupted();
/// Registers / unregisters a temporary file the handler must delete.
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);

}  // namespace sizetopo::signals
