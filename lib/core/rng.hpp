// Reproducible random streams: xoshiro256++ engines keyed by (seed, stream id) through SplitMix64.
#pragma once
#include <cstdint>
#include <limits>

namespace sizetopo {

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mixer with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/// Key of stream `stream` of a run seeded with `seed`. Two mixer rounds separate the seed and the
/// stream id, so nearby seeds and nearby ids give unrelated states (never seed + i).
constexpr std::uint64_t stream_key(std::uint64_t seed, std::uint64_t stream) {
    return mix64(mix64(seed) ^ mix64(stream ^ 0xD1B54A32D192ED03ull));
}

/// xoshiro256++ (Blackman & Vigna 2019): 256-bit state, period 2^256 - 1, passes BigCrush.
/// Satisfies UniformRandomBitGenerator. State is seeded from a key by SplitMix64 iteration.
class Rng {
public:
    using result_type = std::uint64_t;
    /// The engine for stream `stream` of the run seeded with `seed`.
    Rng(std::uint64_t seed, std::uint64_t stream) { reseed(stream_key(seed, stream)); }
    explicit Rng(std::uint64_t key = 0) { reseed(key); }

    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

    result_type operator()() {
        const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    /// Uniform double in [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }
    /// Uniform double in (0, 1]: safe under log().
    double uniform_pos() { return static_cast<double>(((*this)() >> 11) + 1) * 0x1.0p-53; }

    /// Advances the engine by 2^128 steps (Blackman & Vigna's jump polynomial for xoshiro256):
    /// successive jumps of one engine give non-overlapping subsequences of length 2^128.
    void jump() {
        constexpr std::uint64_t polynomial[4] = {0x180ec6d33cfd0abaull, 0xd5a61266f0c9392cull,
                                                 0xa9582618e03fc9aaull, 0x39abdc4529b1661cull};
        std::uint64_t t[4] = {0, 0, 0, 0};
        for (std::uint64_t word : polynomial)
            for (int b = 0; b < 64; ++b) {
                if (word & (std::uint64_t(1) << b))
                    for (int i = 0; i < 4; ++i) t[i] ^= s_[i];
                (*this)();
            }
        for (int i = 0; i < 4; ++i) s_[i] = t[i];
    }

    /// The raw state, for checkpoints.
    const std::uint64_t* state() const { return s_; }
    void set_state(const std::uint64_t s[4]) { for (int i = 0; i < 4; ++i) s_[i] = s[i]; }

private:
    static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    void reseed(std::uint64_t key) {
        for (auto& w : s_) { key += 0x9E3779B97F4A7C15ull; w = mix64(key - 0x9E3779B97F4A7C15ull); }
        if ((s_[0] | s_[1] | s_[2] | s_[3]) == 0) s_[0] = 1;  // the all-zero state is a fixed point
    }
    std::uint64_t s_[4];
};

}  // namespace sizetopo
