// The eight-lane xoshiro256++ (Blackman & Vigna 2019), one variant per SIMD level.
#include "core/lane_rng.hpp"
#include "core/simd.hpp"

namespace sizetopo {

LaneRng::LaneRng(const Rng& base) {
    Rng r = base;
    for (std::size_t l = 0; l < lanes; ++l) {
        r.jump();
        for (int w = 0; w < 4; ++w) s_[w][l] = r.state()[w];
    }
}

Rng LaneRng::lane(std::size_t l) const {
    Rng r;
    const std::uint64_t s[4] = {s_[0][l], s_[1][l], s_[2][l], s_[3][l]};
    r.set_state(s);
    return r;
}

namespace {
constexpr std::size_t L = LaneRng::lanes;
// The eight lanes as K = 8 / W GCC vectors of W lanes, W the width of the target's registers
// (2 for SSE2, 4 for AVX2, 8 for AVX-512), so each operation is one instruction per vector.
// (One typedef per width: GCC 12 applies vector_size to a dependent alias only once.)
template <std::size_t W> struct Vec;
template <> struct Vec<2> { typedef std::uint64_t type __attribute__((vector_size(16))); };
template <> struct Vec<4> { typedef std::uint64_t type __attribute__((vector_size(32))); };
template <> struct Vec<8> { typedef std::uint64_t type __attribute__((vector_size(64))); };
template <std::size_t W>
SIZETOPO_KERNEL void fill_body(std::uint64_t (*state)[L], std::uint64_t* out, std::size_t n) {
    using V = typename Vec<W>::type;
    static_assert(sizeof(V) == 8 * W);
    constexpr std::size_t K = L / W;
    V s0[K], s1[K], s2[K], s3[K];
    for (std::size_t k = 0; k < K; ++k) {
        __builtin_memcpy(&s0[k], state[0] + W * k, sizeof(V));
        __builtin_memcpy(&s1[k], state[1] + W * k, sizeof(V));
        __builtin_memcpy(&s2[k], state[2] + W * k, sizeof(V));
        __builtin_memcpy(&s3[k], state[3] + W * k, sizeof(V));
    }
    for (std::size_t i = 0; i < n; i += L) {
        for (std::size_t k = 0; k < K; ++k) {  // Rng::operator() on W lanes at once
            const V sum = s0[k] + s3[k];
            const V result = ((sum << 23) | (sum >> 41)) + s0[k];
            __builtin_memcpy(out + i + W * k, &result, sizeof(V));
            const V t = s1[k] << 17;
            s2[k] ^= s0[k];
            s3[k] ^= s1[k];
            s1[k] ^= s2[k];
            s0[k] ^= s3[k];
            s2[k] ^= t;
            s3[k] = (s3[k] << 45) | (s3[k] >> 19);
        }
    }
    for (std::size_t k = 0; k < K; ++k) {
        __builtin_memcpy(state[0] + W * k, &s0[k], sizeof(V));
        __builtin_memcpy(state[1] + W * k, &s1[k], sizeof(V));
        __builtin_memcpy(state[2] + W * k, &s2[k], sizeof(V));
        __builtin_memcpy(state[3] + W * k, &s3[k], sizeof(V));
    }
}
void fill_kernel_baseline(std::uint64_t (*state)[L], std::uint64_t* out, std::size_t n) { fill_body<2>(state, out, n); }
SIZETOPO_TARGET_AVX2 void fill_kernel_avx2(std::uint64_t (*state)[L], std::uint64_t* out, std::size_t n) { fill_body<4>(state, out, n); }
SIZETOPO_TARGET_AVX512 void fill_kernel_avx512(std::uint64_t (*state)[L], std::uint64_t* out, std::size_t n) { fill_body<8>(state, out, n); }
}  // namespace

void LaneRng::fill(std::uint64_t* out, std::size_t n) {
    const std::size_t whole = n - n % lanes;
    SIZETOPO_DISPATCH(fill_kernel, s_, out, whole);
    if (whole < n) {  // a last, partial step: its extra outputs are dropped
        std::uint64_t last[lanes];
        SIZETOPO_DISPATCH(fill_kernel, s_, last, lanes);
        for (std::size_t i = whole; i < n; ++i) out[i] = last[i - whole];
    }
}

}  // namespace sizetopo
