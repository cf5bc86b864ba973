// path_sampler.h — the random numbers of one camera path: randomized quasi-Monte Carlo for the
// first dimensions (where nearly all of the image's variance is), independent PCG32 after.
//
// The QMC part is Burley 2020, "Practical Hash-based Owen Scrambling" (JCGT 9(4)), the sampler
// Cycles calls Sobol-Burley: every 2D request is the Sobol (0,2)-sequence (dimensions 0 and 1)
// at a shuffled sample index, both coordinates Owen-scrambled, with a fresh shuffle and fresh
// scrambles per request (padding). Owen scrambling makes each point uniformly distributed, so the
// estimator stays unbiased, while the points of one pixel stratify each 2D projection: the
// error falls faster than 1/sqrt(N) on the smooth integrands of the first bounce.
//
// Determinism: everything is a function of (seed, pixel, sample index, request number), never
// of the thread or of the order in which pixels or passes run.
#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "core/rng.h"

namespace pbr::trace {

namespace sobol {

constexpr uint32_t reverseBits(uint32_t x) {
    x = __builtin_bswap32(x);
    x = ((x & 0x0F0F0F0Fu) << 4) | ((x >> 4) & 0x0F0F0F0Fu);
    x = ((x & 0x33333333u) << 2) | ((x >> 2) & 0x33333333u);
    return ((x & 0x55555555u) << 1) | ((x >> 1) & 0x55555555u);
}

// Laine-Karras style permutation of the bits from the lowest up (Burley 2020, listing 2): a
// base-2 Owen scramble of reverseBits(x).
inline uint32_t laineKarras(uint32_t x, uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Nested uniform (Owen) scramble of x, Burley 2020 listing 3.
inline uint32_t owenScramble(uint32_t x, uint32_t seed) {
    return reverseBits(laineKarras(reverseBits(x), seed));
}

// Sobol dimension 1 before its final bit reversal: the generator is Pascal's triangle mod 2
// (direction numbers v_0 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1)), and by Lucas's theorem
// C(i, j) is odd iff the bits of j are a subset of those of i, so output bit j is the XOR of the
// index bits i over the supersets of j: five butterfly steps instead of a loop over 32 bits.
// dimension1(i) = reverseBits(dimension1Unreversed(i)) (tests/trace/path_sampler_test.cpp
// checks it against the direction-number loop).
constexpr uint32_t dimension1Unreversed(uint32_t index) {
    uint32_t z = index;
    z ^= (z >> 1) & 0x55555555u;
    z ^= (z >> 2) & 0x33333333u;
    z ^= (z >> 4) & 0x0F0F0F0Fu;
    z ^= (z >> 8) & 0x00FF00FFu;
    z ^= (z >> 16) & 0x0000FFFFu;
    return z;
}
inline uint32_t dimension1(uint32_t index) {
    return reverseBits(dimension1Unreversed(index));
}

// reverseBits(y) and dimension1Unreversed(reverseBits(y)) are both linear over GF(2) in the bits
// of y (a bit permutation, then XORs of shifted copies), so each is the XOR of the images of y's
// four bytes: one table per byte position holds both images of every byte value (index in the
// low half, dimension 1 in the high half), 8 KiB in all. Four reads and three XORs replace the
// two bit-twiddling chains of every QMC request's shuffled index and its dimension 1 (callgrind:
// 1658 -> 1598 instructions per canonical sphere path); the same bits
// (tests/trace/path_sampler_test.cpp).
inline constexpr std::array<std::array<uint64_t, 256>, 4> kIndexAndDimension1Tables = [] {
    std::array<std::array<uint64_t, 256>, 4> tables{};
    for (uint32_t k = 0; k < 4; ++k) {
        for (uint32_t b = 0; b < 256; ++b) {
            uint32_t index = reverseBits(b << (8u * k));
            tables[k][b] = uint64_t(index) | (uint64_t(dimension1Unreversed(index)) << 32);
        }
    }
    return tables;
}();

struct IndexAndDimension1 {
    uint32_t index;       // reverseBits(y)
    uint32_t dimension1;  // dimension1Unreversed(reverseBits(y))
};
inline IndexAndDimension1 reversedWithDimension1(uint32_t y) {
    const uint64_t both =
        kIndexAndDimension1Tables[0][y & 0xFFu] ^ kIndexAndDimension1Tables[1][(y >> 8) & 0xFFu] ^
        kIndexAndDimension1Tables[2][(y >> 16) & 0xFFu] ^ kIndexAndDimension1Tables[3][y >> 24];
    return IndexAndDimension1{uint32_t(both), uint32_t(both >> 32)};
}
// reverseBits(y) through the same tables (the low halves).
inline uint32_t reverseBitsByTable(uint32_t y) {
    return uint32_t(
        kIndexAndDimension1Tables[0][y & 0xFFu] ^ kIndexAndDimension1Tables[1][(y >> 8) & 0xFFu] ^
        kIndexAndDimension1Tables[2][(y >> 16) & 0xFFu] ^ kIndexAndDimension1Tables[3][y >> 24]);
}

// A cheap 32-bit integer hash (Wellons' lowbias32) for the per-request seeds.
inline uint32_t hash32(uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

inline uint32_t hashCombine(uint32_t seed, uint32_t v) {
    return seed ^ (v + (seed << 6) + (seed >> 2));
}

// 32-bit fixed point -> float in [0, 1): the top 24 bits, exactly representable, never 1.
inline float toFloat(uint32_t bits) {
    // Through int32: the same value (it is below 2^24), and a vector conversion on x86, where
    // unsigned ones take a sequence (SampleBlock::fill).
    return float(int32_t(bits >> 8)) * 0x1p-24f;
}

inline constexpr std::array<uint16_t, 4096> kReversed12 = [] {
    std::array<uint16_t, 4096> table{};
    for (uint32_t i = 0; i < 4096; ++i) table[i] = uint16_t(reverseBits(i) >> 20);
    return table;
}();

// toFloat(reverseBits(x)), bit for bit: only the low 24 bits of x reach the float, reversed as
// two 12-bit halves by one 8 KiB table (two reads where three byte-table reads took 30 more
// instructions per sphere path, callgrind: 1598 -> 1568). Every scrambled coordinate that ends
// as a float goes through here.
inline float reversedToFloat(uint32_t x) {
    uint32_t r =
        (uint32_t(kReversed12[x & 0xFFFu]) << 12) | uint32_t(kReversed12[(x >> 12) & 0xFFFu]);
    return float(r) * 0x1p-24f;
}

}  // namespace sobol

// The per-request seeds of one pixel: they depend on the pixel's seed and the request number
// only, not on the sample index, so a pixel's samples share one table, filled as far as its
// samples have reached (three hashes per request once per pixel and pass, instead of once per
// sample; a pass of one sample per pixel costs what it did without the table).
class PixelSeeds {
  public:
    // QMC for the first kQmcRequests requests (camera position, then per bounce one 2D for the
    // environment sample and one 2D for the lobe and direction, with one 1D more for the lobe on
    // transmissive materials, ...).
    static constexpr uint32_t kQmcRequests = 12;

    explicit PixelSeeds(uint64_t pixelSeed)
        : rngSeed_(pixelSeed), folded_(uint32_t(pixelSeed ^ (pixelSeed >> 32))) {}

    // Request i's seeds (i < kQmcRequests, counted from 0): the shuffle's, then the x and y
    // scrambles'.
    glm::uvec3 request(uint32_t i) {
        // Past the table the caller must draw from the RNG instead (a read here would be out of
        // the std::array's bounds).
        assert(i < kQmcRequests);
        if (i >= filled_) fill(i);
        return request_[i];
    }
    uint64_t rngSeed() const { return rngSeed_; }

  private:
    // Out of line: after a pixel's first sample the table holds what the next ones ask for.
    [[gnu::noinline]] void fill(uint32_t i) {
        assert(i < kQmcRequests);
        for (; filled_ <= i; ++filled_) {
            uint32_t seed = sobol::hash32(folded_ + 0x9e3779b9u * (filled_ + 1u));
            request_[filled_] =
                glm::uvec3(seed, sobol::hashCombine(seed, 1u), sobol::hashCombine(seed, 2u));
        }
    }

    uint64_t rngSeed_;
    uint32_t folded_;
    uint32_t filled_ = 0;
    std::array<glm::uvec3, kQmcRequests> request_;
};

// The 2D QMC points of a run of one pixel's consecutive samples, request by request: the first
// sample of the run that asks for request r computes r's points for every sample of the run in
// one loop, which the compiler vectorizes (16 or 8 samples per AVX-512 or AVX2 instruction). The
// scalar chain of hashes, bit reversals and table reads was 17% of a canonical sphere path's
// instructions; by runs, 1298 -> 1226 instructions per path (callgrind, `bench trace --size 64
// --spp 64 --threads 1 --reference-spp 1 --max-spp 1`). The points are PathSampler::next2D's,
// bit for bit (tests/trace/path_sampler_test.cpp). A run's samples that never reach request r
// (those that miss the model) cost one vector lane each.
class SampleBlock {
  public:
    static constexpr int kMaxSamples = 64;
    static constexpr uint32_t kQmcRequests = PixelSeeds::kQmcRequests;

    // Samples first .. first + count - 1 (1 <= count <= kMaxSamples) of the pixel whose seeds are
    // `pixel`, which must outlive the block.
    SampleBlock(PixelSeeds& pixel, uint32_t first, int count)
        : pixel_(&pixel), first_(first), count_(count) {
        assert(count >= 1 && count <= kMaxSamples);
    }
    SampleBlock(const SampleBlock&) = delete;
    SampleBlock& operator=(const SampleBlock&) = delete;

    // Request `request`'s points for the whole run (x[lane], y[lane]), whether the run is
    // vectorized() or not: the tracer takes every sample's camera point (request 0) this way.
    struct Points {
        const float* x;
        const float* y;
    };
    Points points(uint32_t request) {
        assert(request < kQmcRequests);
        if (!(ready_ & (1u << request))) fill(request);
        return Points{xs_[request], ys_[request]};
    }
    // Request `request`'s point for sample first + lane.
    glm::vec2 point(uint32_t request, int lane) {
        assert(lane >= 0 && lane < count_);
        const Points p = points(request);
        return glm::vec2(p.x[lane], p.y[lane]);
    }
    PixelSeeds& pixelSeeds() const { return *pixel_; }
    // Whether the run is long enough for fill's vector loop (8 lanes): a shorter one (the first
    // passes of `pbrview trace`, the GUI's one-sample passes) leaves its samplers to compute
    // their own points, only for the requests each one reaches.
    static constexpr int kMinVectorSamples = 8;
    bool vectorized() const { return count_ >= kMinVectorSamples; }
    uint32_t firstSample() const { return first_; }

  private:
    // Out of line (path_sampler.cpp, built for x86-64-v4, x86-64-v3 and the baseline): one loop
    // over the run's samples.
    void fill(uint32_t request);

    PixelSeeds* pixel_;
    uint32_t first_;
    int count_;
    uint32_t ready_ = 0;  // bit r: xs_[r] and ys_[r] hold request r's points
    float xs_[kQmcRequests][kMaxSamples];
    float ys_[kQmcRequests][kMaxSamples];
};

class PathSampler {
  public:
    static constexpr uint32_t kQmcRequests = PixelSeeds::kQmcRequests;

    // `pixel` must outlive the sampler (the tracer builds one per pixel and pass, and draws its
    // samples one after the other).
    PathSampler(PixelSeeds& pixel, uint32_t sampleIndex)
        : seeds_(&pixel),
          reversedIndex_(sobol::reverseBitsByTable(sampleIndex)),
          sampleIndex_(sampleIndex) {}
    // Sample block.firstSample() + lane, whose 2D QMC points come from `block` (which must
    // outlive the sampler): the same numbers as PathSampler(block.pixelSeeds(), that index).
    // It starts at request `firstRequest`: the caller has taken the ones before from
    // block.points() (the tracer's camera points).
    PathSampler(SampleBlock& block, int lane, uint32_t firstRequest = 0)
        : seeds_(&block.pixelSeeds()),
          block_(block.vectorized() ? &block : nullptr),
          lane_(lane),
          // Only the requests the block does not serve need it (reversedIndex()).
          reversedIndex_(block_ ? 0u
                                : sobol::reverseBitsByTable(block.firstSample() + uint32_t(lane))),
          request_(firstRequest),
          sampleIndex_(block.firstSample() + uint32_t(lane)) {}
    // The same sequence with a seed table of its own (tests and one-off callers).
    PathSampler(uint64_t pixelSeed, uint32_t sampleIndex)
        : owned_(std::in_place, pixelSeed),
          seeds_(&*owned_),
          reversedIndex_(sobol::reverseBitsByTable(sampleIndex)),
          sampleIndex_(sampleIndex) {}
    PathSampler(const PathSampler&) = delete;
    PathSampler& operator=(const PathSampler&) = delete;

    // Two 32-bit fixed-point coordinates in [0, 2^32).
    glm::uvec2 next2DBits() {
        if (request_ >= kQmcRequests) {
            ++request_;
            uint32_t a = rng().nextUint();
            return glm::uvec2(a, rng().nextUint());
        }
        glm::uvec2 r = scrambled2D();
        return glm::uvec2(sobol::reverseBitsByTable(r.x), sobol::reverseBitsByTable(r.y));
    }
    glm::vec2 next2D() {
        if (request_ >= kQmcRequests) {
            glm::uvec2 b = next2DBits();
            return glm::vec2(sobol::toFloat(b.x), sobol::toFloat(b.y));
        }
        if (block_) return block_->point(request_++, lane_);
        glm::uvec2 r = scrambled2D();
        return glm::vec2(sobol::reversedToFloat(r.x), sobol::reversedToFloat(r.y));
    }
    // One dimension: the Owen-scrambled van der Corput sequence at a shuffled index.
    float next1D() {
        if (request_ >= kQmcRequests) {
            ++request_;
            return rng().nextFloat();
        }
        glm::uvec3 seeds = nextSeeds();
        uint32_t index = sobol::reverseBitsByTable(sobol::laineKarras(reversedIndex(), seeds.x));
        return sobol::reversedToFloat(sobol::laineKarras(index, seeds.y));
    }
    // Independent numbers (Russian roulette and the deep bounces).
    float nextIndependent() { return rng().nextFloat(); }

  private:
    // The next QMC request's 2D point before its final bit reversal (the Owen scramble is
    // reverseBits(laineKarras(.)), and the reversal is left to the caller, who may need only the
    // 24 bits that a float keeps).
    glm::uvec2 scrambled2D() {
        glm::uvec3 seeds = nextSeeds();
        // The shuffled index owenScramble(sampleIndex, seed); Sobol dimension 0 is
        // reverseBits(index) and dimension 1 reverseBits(dimension1Unreversed(index)), so their
        // Owen scrambles reverseBits(laineKarras(reverseBits(.))) lose two reversals each.
        const sobol::IndexAndDimension1 shuffled =
            sobol::reversedWithDimension1(sobol::laineKarras(reversedIndex(), seeds.x));
        return glm::uvec2(sobol::laineKarras(shuffled.index, seeds.y),
                          sobol::laineKarras(shuffled.dimension1, seeds.z));
    }
    // reverseBits(sampleIndex_), the Owen shuffle's input: computed up front unless a block
    // serves the 2D requests (the 1D ones of transmissive materials then compute it each time).
    uint32_t reversedIndex() const {
        return block_ ? sobol::reverseBitsByTable(sampleIndex_) : reversedIndex_;
    }
    // Callers check request_ < kQmcRequests first.
    glm::uvec3 nextSeeds() { return seeds_->request(request_++); }
    // Seeded on first use: most camera paths (every one that ends within the QMC requests
    // without reaching Russian roulette) never draw from it, and seeding costs two 64-bit
    // hashes. The stream is the same whenever it starts.
    Pcg32& rng() {
        if (!rng_) seedRng();
        return *rng_;
    }
    // Out of line: the rare path stays out of the integrator's loop, and GCC's
    // -Wmaybe-uninitialized no longer mistakes the optional's state for unset.
    [[gnu::noinline]] void seedRng() { rng_.emplace(hashSeed(seeds_->rngSeed(), sampleIndex_)); }

    // Empty when the caller holds the table; the sampler points into itself otherwise, hence no
    // copies.
    std::optional<PixelSeeds> owned_;
    PixelSeeds* seeds_;
    SampleBlock* block_ = nullptr;  // next2D's QMC points, where the tracer computes them by run
    int lane_ = 0;
    uint32_t reversedIndex_;
    uint32_t request_ = 0;
    uint32_t sampleIndex_;
    std::optional<Pcg32> rng_;
};

}  // namespace pbr::trace
