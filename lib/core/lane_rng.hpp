// Eight xoshiro256++ engines stepped side by side, so that the compiler keeps them in SIMD
// registers: the random bits of the Monte Carlo's batch samplers. Lane l starts from the base
// engine jumped l + 1 times (Rng::jump), so the lanes are non-overlapping 2^128-long
// subsequences of the base stream and everything stays derived from (seed, stream id).
#pragma once
#include <bit>
#include <cstddef>
#include <cstdint>
#include "core/rng.hpp"

namespace sizetopo {

class LaneRng {
public:
    static constexpr std::size_t lanes = 8;
    /// Lanes derived from `base` (which is not advanced: the caller may keep drawing from it).
    explicit LaneRng(const Rng& base);
    /// out[lanes * i + l] = output i of lane l for the n outputs (when n is not a multiple of
    /// `lanes`, the last step's extra outputs are dropped). The same numbers on every CPU
    /// (integer arithmetic; vectorised per core/simd.hpp).
    void fill(std::uint64_t* out, std::size_t n);
    /// The state of lane l as an Rng (for tests: it continues where the lane stands).
    Rng lane(std::size_t l) const;

private:
    alignas(64) std::uint64_t s_[4][lanes];
};

/// Uniform on [0, 1) from the top 52 bits (exponent trick: no integer-to-double conversion, so
/// it vectorises on every SIMD level).
inline double uniform_from_bits(std::uint64_t bits) {
    return std::bit_cast<double>((bits >> 12) | 0x3ff0000000000000ull) - 1.0;
}
/// Uniform on [-1, 1) from the top 52 bits.
inline double symmetric_uniform_from_bits(std::uint64_t bits) {
    return std::bit_cast<double>((bits >> 12) | 0x4000000000000000ull) - 3.0;
}

}  // namespace sizetopo
