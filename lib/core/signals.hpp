// SIGINT/SIGTERM handling shared by all tools: temporary outputs are removed, and long runs
// can poll for a graceful stop (write a checkpoint, exit with code 5).
#pragma once
#include <string>

namespace sizetopo::signals {

/// Installs the handlers (idempotent). Until a long run calls set_cooperative(true), a signal
/// removes every registered temporary file and exits with code 5 at once.
void install();
/// With cooperative mode on, the first signal only raises the flag polled by interrupted(), so
/// the run can stop cleanly (a checkpoint, exit 5). A second signal is only acknowledged on
/// stderr: `timeout`, Make and a terminal's Ctrl-C signal the process and then its group, so one
/// request often arrives twice, and exiting then would lose the checkpoint being written. A third
/// signal removes the temporaries and exits 5 at once, printing the exit note (set_exit_note).
void set_cooperative(bool on);
/// The line printed when a third signal (or a signal outside cooperative mode) ends the process
/// at once: what was kept, e.g. the last complete checkpoint. Truncated to 1 KiB.
void set_exit_note(const std::string& note);
/// True once SIGINT or SIGTERM has arrived.
bool interrupted();
/// Registers / unregisters a temporary file the handler must delete.
void register_temporary(const std::string& path);
void unregister_temporary(const std::string& path);

}  // namespace sizetopo::signals
