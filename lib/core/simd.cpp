// CPU detection and the override of the SIMD level.
#include "core/simd.hpp"
#include <atomic>

namespace sizetopo::simd {

namespace {
Level detect() {
#if defined(__x86_64__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512bw"))
        return Level::avx512;
    if (__builtin_cpu_supports("avx2")) return Level::avx2;
#endif
    return Level::baseline;
}
std::atomic<int>& current() {
    static std::atomic<int> l{int(detected())};
    return l;
}
}  // namespace

Level detected() {
    static const Level l = detect();
    return l;
}
Level level() { return Level(current().load(std::memory_order_relaxed)); }
void set_level(Level l) { current().store(int(l) < int(detected()) ? int(l) : int(detected()), std::memory_order_relaxed); }
const char* name(Level l) { return l == Level::avx512 ? "avx512" : l == Level::avx2 ? "avx2" : "baseline"; }

}  // namespace sizetopo::simd
