// The particles of 4 or 8 pair contacts in SIMD lanes. AVX2: hardware gathers (vgatherdpd),
// 2.7× faster than lane-by-lane loads on the Zen 5 development machine (measured 1.4 against
// 3.7–4.7 ns per contact and Vec3 array). AVX-512: one load of each lane's whole Vec3 and a
// transpose, which made the contact kernel 18 % faster than the zmm gathers did (the kernel's
// share of a step's perf samples against the unchanged per-particle pass: 0.568 → 0.693). Only
// callable from functions compiled for the matching SIMD level (contact_registry.cpp), whose
// values they equal bit for bit (tests/dem/test_contact_batch.cpp).
#pragma once
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "core/simd.hpp"
#include "dem/contact_kernel.hpp"

namespace sizetopo::dem::gather_x86 {

#if defined(__x86_64__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#define SIZETOPO_GATHER_AVX512 [[gnu::always_inline]] SIZETOPO_TARGET_AVX512 inline  // [[...]] first: clang requires it
#define SIZETOPO_GATHER_AVX2 [[gnu::always_inline]] SIZETOPO_TARGET_AVX2 inline

/// (x, y, z, 0) of Vec3 number `lo` in the low half, of number `hi` in the high half.
SIZETOPO_GATHER_AVX512 __m512d two_rows(const double* base, std::uint32_t lo, std::uint32_t hi) {
    const __m256d low = _mm256_maskz_loadu_pd(__mmask8(0x7), base + 3 * std::size_t(lo));
    const __m256d high = _mm256_maskz_loadu_pd(__mmask8(0x7), base + 3 * std::size_t(hi));
    // The zero-masked forms here and below: GCC 12's unmasked ones start from
    // _mm512_undefined_pd(), which it then warns may be uninitialized (GCC PR 105593).
    const __m512d zero_high = _mm512_maskz_insertf64x4(__mmask8(0xFF), _mm512_setzero_pd(), low, 0);
    return _mm512_maskz_insertf64x4(__mmask8(0xFF), zero_high, high, 1);
}
/// v[index[0..7]] in x, y, z lanes: each lane's Vec3 in one load (masked to 3 elements, so the
/// last Vec3 of an array is never read past), two lanes to a register, then unpacks and
/// two-source permutes: 22 instructions where three zmm gathers were.
SIZETOPO_GATHER_AVX512 V3<lanes::Lanes<8>> transpose_gather3(const Vec3* v, const std::uint32_t* index) {
    using T = lanes::Lanes<8>;
    const double* base = v->data();
    const __m512d a = two_rows(base, index[0], index[4]), b = two_rows(base, index[1], index[5]),
                  c = two_rows(base, index[2], index[6]), d = two_rows(base, index[3], index[7]);  // x y z 0 | x y z 0
    const __mmask8 all = 0xFF;
    const __m512d ab_xz = _mm512_maskz_unpacklo_pd(all, a, b), cd_xz = _mm512_maskz_unpacklo_pd(all, c, d);  // x0 x1 z0 z1 | x4 x5 z4 z5
    const __m512d ab_y = _mm512_maskz_unpackhi_pd(all, a, b), cd_y = _mm512_maskz_unpackhi_pd(all, c, d);    // y0 y1 0 0 | y4 y5 0 0
    // Lanes 0 1 from the first source, 2 3 from the second (index 8 + …), then 4 5 and 6 7 alike.
    const __m512i first = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), third = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    return {T(_mm512_permutex2var_pd(ab_xz, first, cd_xz)), T(_mm512_permutex2var_pd(ab_y, first, cd_y)),
            T(_mm512_permutex2var_pd(ab_xz, third, cd_xz))};
}
SIZETOPO_GATHER_AVX512 ParticleLanes<lanes::Lanes<8>> particles8(const PairBatch& b, std::size_t k) {
    const std::uint32_t *ii = b.table->i.data() + k, *jj = b.table->j.data() + k;
    return {transpose_gather3(b.position, ii), transpose_gather3(b.position, jj),
            transpose_gather3(b.velocity, ii), transpose_gather3(b.velocity, jj),
            transpose_gather3(b.angular_velocity, ii), transpose_gather3(b.angular_velocity, jj)};
}

SIZETOPO_GATHER_AVX2 __m128i triple4(const std::uint32_t* index) {
    const __m128i i = _mm_loadu_si128(reinterpret_cast<const __m128i*>(index));
    return _mm_add_epi32(i, _mm_add_epi32(i, i));
}
SIZETOPO_GATHER_AVX2 __m256d gather4(__m128i offsets, const double* base) {
    const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, offsets, all, 8);
}
SIZETOPO_GATHER_AVX2 V3<lanes::Lanes<4>> gather3(const Vec3* v, __m128i offsets) {
    using T = lanes::Lanes<4>;
    const double* base = v->data();
    return {T(gather4(offsets, base)), T(gather4(offsets, base + 1)),
            T(gather4(offsets, base + 2))};
}
SIZETOPO_GATHER_AVX2 ParticleLanes<lanes::Lanes<4>> particles4(const PairBatch& b, std::size_t k) {
    const __m128i oi = triple4(b.table->i.data() + k), oj = triple4(b.table->j.data() + k);
    return {gather3(b.position, oi), gather3(b.position, oj), gather3(b.velocity, oi),
            gather3(b.velocity, oj), gather3(b.angular_velocity, oi), gather3(b.angular_velocity, oj)};
}

#undef SIZETOPO_GATHER_AVX512
#undef SIZETOPO_GATHER_AVX2
#pragma GCC diagnostic pop
#else  // other CPUs: the lane-by-lane gathers (the levels are then never above baseline anyway)
[[gnu::always_inline]] inline ParticleLanes<lanes::Lanes<8>> particles8(const PairBatch& b, std::size_t k) {
    return gather_particles<lanes::Lanes<8>>(b, k);
}
[[gnu::always_inline]] inline ParticleLanes<lanes::Lanes<4>> particles4(const PairBatch& b, std::size_t k) {
    return gather_particles<lanes::Lanes<4>>(b, k);
}
#endif

}  // namespace sizetopo::dem::gather_x86
