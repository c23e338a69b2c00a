// When the per-particle and per-contact loops of a time step run on several threads.
#pragma once
#include <cstddef>

namespace sizetopo::dem {

/// Loops over fewer items than this run on one thread: below it, starting the threads costs more
/// than the work. Measured on the 2-core VM, the first 2.5 ms of the 5000-sphere
/// deposition (up to 1700 spheres) on 2 threads: 13.3–15.4 s with 512, 15.7–17.0 s with 256,
/// 17.3 s with 1024, 21.4 s with 4096 (17.6–18.1 s on one thread). Again with the shares that
/// follow the cores' speeds (core/shared_work.hpp), the first 1.5 ms, 5 interleaved runs each
/// (medians): 4.75 s with 256, 4.74 s with 512, 6.19 s with 1024. Results never depend on it
/// (every loop writes per item, in a fixed order). Tests set 0 to exercise the parallel paths.
inline std::size_t parallel_threshold = 512;

}  // namespace sizetopo::dem
