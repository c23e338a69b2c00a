// Progress on stderr: a redrawn bar with rate and ETA on a terminal, a log line every few seconds
// otherwise (readable in Slurm logs), nothing when quiet.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>

namespace sizetopo {

enum class ProgressMode { automatic, bar, log, none };
/// Parses "auto" | "bar" | "log" | "none".
ProgressMode parse_progress_mode(const std::string& s);

class Progress {
public:
    /// `total` units of work (0: unknown), `label` printed in front.
    Progress(std::string label, double total, ProgressMode mode, double log_interval_s = 5.0);
    ~Progress();
    /// Reports `done` units finished; `detail` is appended (e.g. "t=1.2e-3 s KE=4e-12 J").
    /// Cheap when called often: it only formats when something is due to be printed.
    void update(double done, const std::string& detail = "");
    /// True when the next update() would print (lets callers skip building `detail`).
    bool due() const;
    /// Prints the final line (bar mode) or a closing log line.
    void finish(const std::string& detail = "");
private:
    using Clock = std::chrono::steady_clock;
    std::string label_;
    double total_;
    ProgressMode mode_;
    double interval_;
    Clock::time_point start_, last_;
    bool finished_ = false;
    double last_done_ = 0.0;
};

}  // namespace sizetopo
