// Progress reporter.
#include "core/progress.hpp"
#include <cmath>
#include <cstdio>
#include <unistd.h>
#include "core/error.hpp"

namespace sizetopo {

ProgressMode parse_progress_mode(const std::string& s) {
    if (s == "auto") return ProgressMode::automatic;
    if (s == "bar") return ProgressMode::bar;
    if (s == "log") return ProgressMode::log;
    if (s == "none") return ProgressMode::none;
    usage_error("--progress: expected auto, bar, log or none, got '" + s + "'");
}

Progress::Progress(std::string label, double total, ProgressMode mode, double log_interval_s)
    : label_(std::move(label)), total_(total), mode_(mode), interval_(log_interval_s) {
    if (mode_ == ProgressMode::automatic) mode_ = isatty(STDERR_FILENO) ? ProgressMode::bar : ProgressMode::log;
    start_ = last_ = Clock::now();
    if (mode_ == ProgressMode::bar) interval_ = 0.2;
}

Progress::~Progress() {
    if (!finished_ && mode_ == ProgressMode::bar) std::fputc('\n', stderr);
}

bool Progress::due() const {
    if (mode_ == ProgressMode::none) return false;
    return std::chrono::duration<double>(Clock::now() - last_).count() >= interval_;
}

static std::string format_seconds(double s) {
    char buf[32];
    if (!std::isfinite(s) || s < 0) return "?";
    if (s < 60) std::snprintf(buf, sizeof buf, "%.0fs", s);
    else if (s < 3600) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(s) % 60);
    else std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), (int(s) % 3600) / 60);
    return buf;
}

void Progress::update(double done, const std::string& detail) {
    if (!due()) return;
    last_ = Clock::now();
    last_done_ = done;
    const double elapsed = std::chrono::duration<double>(last_ - start_).count();
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = (total_ > 0 && rate > 0) ? (total_ - done) / rate : NAN;
    if (mode_ == ProgressMode::bar) {
        const int width = 30;
        const double frac = total_ > 0 ? std::fmin(done / total_, 1.0) : 0.0;
        const int fill = int(frac * width);
        std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%% %.3g/s ETA %s %s\033[K", label_.c_str(), fill,
                     "##############################", width - fill, "", 100 * frac, rate,
                     format_seconds(eta).c_str(), detail.c_str());
    } else {
        std::fprintf(stderr, "%s: %.6g/%.6g (%.1f%%) %.3g/s elapsed %s ETA %s %s\n", label_.c_str(), done, total_,
                     total_ > 0 ? 100 * done / total_ : 0.0, rate, format_seconds(elapsed).c_str(),
                     format_seconds(eta).c_str(), detail.c_str());
    }
    std::fflush(stderr);
}

void Progress::finish(const std::string& detail) {
    if (finished_) return;
    finished_ = true;
    if (mode_ == ProgressMode::none) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    // "deposit: done in 3s; stopped by rest after 1000 steps" (no dangling separator without a detail).
    const std::string tail = detail.empty() ? "" : "; " + detail;
    if (mode_ == ProgressMode::bar) std::fprintf(stderr, "\r%s: done in %s%s\033[K\n", label_.c_str(), format_seconds(elapsed).c_str(), tail.c_str());
    else std::fprintf(stderr, "%s: done in %s%s\n", label_.c_str(), format_seconds(elapsed).c_str(), tail.c_str());
}

}  // namespace sizetopo
