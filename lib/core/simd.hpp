// Runtime SIMD dispatch for the vectorised kernels: one C++ body per kernel, compiled for the
// x86-64 baseline (SSE2), for AVX2 and for AVX-512, and the variant picked per call from the CPU
// (overridable for tests). The sources holding kernels are compiled without FMA contraction
// (Makefile, SIMD_SRC), so every variant computes the same bits and a run's output does not
// depend on the CPU's instruction set.
#pragma once

namespace sizetopo::simd {

enum class Level { baseline = 0, avx2 = 1, avx512 = 2 };

/// The best level this CPU supports (AVX-512 needs F, DQ, VL and BW).
Level detected();
/// The level the kernels use: detected(), or lower after set_level().
Level level();
/// Forces the kernels down to `l` (clamped to detected()); for tests and comparisons.
void set_level(Level l);
/// "baseline", "avx2" or "avx512".
const char* name(Level l);

/// W lanes of doubles and of 64-bit integers as GCC vectors (W = 2, 4, 8: one SSE2, AVX2 or
/// AVX-512 register), or as plain scalars (W = 1), with the few operations kernels need beyond
/// arithmetic. Code written on Pack<W> computes lane by lane what scalar code computes, so the
/// same kernel gives the same bits for every W. Masks (M) are all ones or all zeros per lane
/// and are built without vector comparisons (which GCC 12 splits into scalar ones for AVX-512):
/// from sign bits.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // only ever inlined (no vector crosses a call)
template <int W> struct Pack;
template <> struct Pack<1> {
    using F = double;
    using M = long long;
    [[gnu::always_inline]] static F load(const double* p) { return *p; }
    [[gnu::always_inline]] static void store(double* p, F v) { *p = v; }
    [[gnu::always_inline]] static M bits(F v) { return __builtin_bit_cast(M, v); }
    [[gnu::always_inline]] static F keep(M m, F v) { return __builtin_bit_cast(F, bits(v) & m); }  ///< v where m is set, else +0
    [[gnu::always_inline]] static bool any_sign(M m) { return m < 0; }            ///< a lane with its sign bit set
    [[gnu::always_inline]] static M lanes_below(int n) { return (0LL - n) >> 63; }  ///< all ones in lanes 0 .. n-1
};
#define SIZETOPO_PACK(W)                                                                          \
    template <> struct Pack<W> {                                                                  \
        typedef double F __attribute__((vector_size(8 * W)));                                     \
        typedef long long M __attribute__((vector_size(8 * W)));                                  \
        [[gnu::always_inline]] static F load(const double* p) {                                   \
            F v;                                                                                  \
            __builtin_memcpy(&v, p, sizeof v);                                                    \
            return v;                                                                             \
        }                                                                                         \
        [[gnu::always_inline]] static void store(double* p, F v) { __builtin_memcpy(p, &v, sizeof v); } \
        [[gnu::always_inline]] static M bits(F v) { return (M)v; }                                \
        [[gnu::always_inline]] static F keep(M m, F v) { return (F)((M)v & m); }                  \
        [[gnu::always_inline]] static bool any_sign(M m) {                                        \
            long long a = 0;                                                                      \
            for (int l = 0; l < W; ++l) a |= m[l];                                                \
            return a < 0;                                                                         \
        }                                                                                         \
        [[gnu::always_inline]] static M lanes_below(int n) {                                      \
            M index;                                                                              \
            for (int l = 0; l < W; ++l) index[l] = l;                                             \
            return (index - n) >> 63;                                                             \
        }                                                                                         \
    };
SIZETOPO_PACK(2)
SIZETOPO_PACK(4)
SIZETOPO_PACK(8)
#undef SIZETOPO_PACK
#pragma GCC diagnostic pop

}  // namespace sizetopo::simd

/// A kernel body: always inlined, so it is compiled for the target of each variant calling it.
#define SIZETOPO_KERNEL [[gnu::always_inline]] inline
#if defined(__x86_64__)
#define SIZETOPO_TARGET_AVX2 __attribute__((target("avx2")))
#if defined(__clang__)  // make tsan: clang has no prefer-vector-width in target strings
#define SIZETOPO_TARGET_AVX512 __attribute__((target("avx2,avx512f,avx512dq,avx512vl,avx512bw")))
#else
#define SIZETOPO_TARGET_AVX512 __attribute__((target("avx2,avx512f,avx512dq,avx512vl,avx512bw,prefer-vector-width=512")))
#endif
#else
#define SIZETOPO_TARGET_AVX2
#define SIZETOPO_TARGET_AVX512
#endif

/// Defines NAME_baseline, NAME_avx2 and NAME_avx512, each calling the kernel body BODY with the
/// same arguments; SIZETOPO_DISPATCH(NAME, args...) calls the one for simd::level().
#define SIZETOPO_VARIANTS(NAME, BODY, PARAMS, ARGS)                 \
    void NAME##_baseline PARAMS { BODY ARGS; }                      \
    SIZETOPO_TARGET_AVX2 void NAME##_avx2 PARAMS { BODY ARGS; }     \
    SIZETOPO_TARGET_AVX512 void NAME##_avx512 PARAMS { BODY ARGS; }
#define SIZETOPO_DISPATCH(NAME, ...)                                                \
    do {                                                                            \
        switch (::sizetopo::simd::level()) {                                        \
            case ::sizetopo::simd::Level::avx512: NAME##_avx512(__VA_ARGS__); break; \
            case ::sizetopo::simd::Level::avx2: NAME##_avx2(__VA_ARGS__); break;     \
            default: NAME##_baseline(__VA_ARGS__); break;                           \
        }                                                                           \
    } while (0)
