// rng.h — PCG32 (O'Neill 2014, pcg-random.org, "PCG XSH RR 64/32"): small, fast, and seeded per
// (pixel, sample) so results do not depend on thread scheduling.
#pragma once

#include <cstdint>

namespace pbr {

class Pcg32 {
  public:
    explicit Pcg32(uint64_t seed, uint64_t stream = 0x5851f42d4c957f2dULL) {
        increment_ = (stream << 1u) | 1u;
        state_ = 0;
        nextUint();
        state_ += seed;
        nextUint();
    }

    uint32_t nextUint() {
        uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + increment_;
        uint32_t xorShifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = static_cast<uint32_t>(old >> 59u);
        return (xorShifted >> rot) | (xorShifted << ((~rot + 1u) & 31u));
    }

    // Uniform in [0, 1): the top 24 bits, so the result is exactly representable and never 1.
    float nextFloat() { return static_cast<float>(nextUint() >> 8) * 0x1p-24f; }

  private:
    uint64_t state_;
    uint64_t increment_;
};

// Mixes several integers into one well-distributed seed (SplitMix64 finaliser).
inline uint64_t hashSeed(uint64_t a, uint64_t b = 0, uint64_t c = 0) {
    uint64_t x = a * 0x9E3779B97F4A7C15ULL ^ (b + 0x632BE59BD9B4E019ULL) * 0xC2B2AE3D27D4EB4FULL ^
                 (c + 0x165667B19E3779F9ULL) * 0x94D049BB133111EBULL;
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ULL;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

}  // namespace pbr
