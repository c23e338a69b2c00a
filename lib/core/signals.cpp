// Signal handlers; only async-signal-safe calls (unlink, _exit) inside the handler.
#include "core/signals.hpp"
#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>
#include <unistd.h>

namespace sizetopo::signals {
namespace {
constexpr int max_temporaries = 64;
constexpr int max_path = 4096;
// Fixed storage the handler can read without allocating.
char temporaries[max_temporaries][max_path];
std::atomic<bool> slot_used[max_temporaries];
std::atomic<bool> flag{false};
std::atomic<bool> cooperative{false};
std::atomic<int> count{0};
std::mutex registry_mutex;

void remove_temporaries() {
    for (int i = 0; i < max_temporaries; ++i)
        if (slot_used[i].load()) ::unlink(temporaries[i]);
}

// The exit note, double-buffered so that set_exit_note() never changes the text the handler reads.
constexpr int max_note = 1024;
char notes[2][max_note];
std::atomic<int> note_slot{-1};

void say(const char* text) {
    std::size_t n = 0;
    while (n < std::size_t(max_note) && text[n]) ++n;
    if (::write(2, text, n) < 0) return;
}

extern "C" void on_signal(int) {
    const int n = count.fetch_add(1) + 1;
    flag.store(true);
    if (cooperative.load() && n == 1) return;
    if (cooperative.load() && n == 2) {
        say("second signal: still stopping cleanly (finishing the checkpoint); a third signal stops at once\n");
        return;
    }
    remove_temporaries();
    if (const int k = note_slot.load(); k >= 0) say(notes[k]);
    _exit(5);
}
}  // namespace

void install() {
    static bool done = false;
    if (done) return;
    done = true;
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

void set_cooperative(bool on) { cooperative.store(on); }

void set_exit_note(const std::string& note) {
    std::lock_guard lock(registry_mutex);
    const int k = note_slot.load() == 0 ? 1 : 0;
    std::string text = note.substr(0, max_note - 2);
    if (text.empty() || text.back() != '\n') text += '\n';
    std::memcpy(notes[k], text.c_str(), text.size() + 1);
    note_slot.store(k);
}
bool interrupted() { return flag.load(); }

void register_temporary(const std::string& path) {
    std::lock_guard lock(registry_mutex);
    for (int i = 0; i < max_temporaries; ++i) {
        if (!slot_used[i].load()) {
            std::strncpy(temporaries[i], path.c_str(), max_path - 1);
            temporaries[i][max_path - 1] = '\0';
            slot_used[i].store(true);
            return;
        }
    }
}

void unregister_temporary(const std::string& path) {
    std::lock_guard lock(registry_mutex);
    for (int i = 0; i < max_temporaries; ++i)
        if (slot_used[i].load() && path == temporaries[i]) { slot_used[i].store(false); return; }
}

}  // namespace sizetopo::signals
