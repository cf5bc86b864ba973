// The path sampler (Owen-scrambled Sobol, Burley 2020): the fast Sobol dimension 1 equals the
// direction-number definition, each pixel's points stratify like a (0,2)-sequence, and across
// pixels every point is uniform (what keeps the estimator unbiased).
#include <set>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "trace/path_sampler.h"

namespace pbr::test {
namespace {

using namespace trace;

TEST(PathSampler, FastSobolDimensionOneMatchesTheDirectionNumbers) {
    auto reference = [](uint32_t index) {
        uint32_t result = 0;
        for (uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1)
            if (index & 1u) result ^= v;
        return result;
    };
    Pcg32 rng(5);
    for (uint32_t i = 0; i < 4096; ++i) ASSERT_EQ(sobol::dimension1(i), reference(i)) << i;
    for (int i = 0; i < 100000; ++i) {
        uint32_t index = rng.nextUint();
        ASSERT_EQ(sobol::dimension1(index), reference(index)) << index;
    }
}

TEST(PathSampler, FirstSixteenPointsOfAPixelFillEveryElementaryInterval) {
    // A (0,2)-sequence, and Owen scrambling keeps the property: the first 2^4 points put exactly
    // one point in each cell of the 16x1, 8x2, 4x4, 2x8 and 1x16 partitions, for every request.
    for (uint64_t pixel = 0; pixel < 50; ++pixel) {
        for (uint32_t request = 0; request < PathSampler::kQmcRequests; ++request) {
            std::vector<glm::vec2> points;
            for (uint32_t s = 0; s < 16; ++s) {
                PathSampler sampler(hashSeed(3, pixel), s);
                glm::vec2 p(0.0f);
                for (uint32_t r = 0; r <= request; ++r) p = sampler.next2D();
                points.push_back(p);
            }
            for (int bitsX = 0; bitsX <= 4; ++bitsX) {
                std::set<int> cells;
                for (glm::vec2 p : points)
                    cells.insert(int(p.x * float(1 << bitsX)) * 16 +
                                 int(p.y * float(1 << (4 - bitsX))));
                EXPECT_EQ(cells.size(), 16u)
                    << "pixel " << pixel << " request " << request << " partition " << (1 << bitsX)
                    << "x" << (1 << (4 - bitsX));
            }
        }
    }
}

TEST(PathSampler, EachPointIsUniformAcrossPixels) {
    // Chi-square over 16 x 16 cells for sample 5's request 2 (2D) and request 0 (1D after a 2D),
    // 65536 pixels: 255 degrees of freedom, 99.9% quantile 330.5.
    constexpr int kPixels = 65536, kCells = 16;
    std::vector<int> counts2d(kCells * kCells, 0), counts1d(kCells * kCells, 0);
    for (int pixel = 0; pixel < kPixels; ++pixel) {
        PathSampler sampler(hashSeed(9, uint64_t(pixel)), 5);
        glm::vec2 a = sampler.next2D();
        sampler.next2D();
        glm::vec2 c = sampler.next2D();
        float d = sampler.next1D();
        counts2d[size_t(int(c.x * kCells) * kCells + int(c.y * kCells))]++;
        counts1d[size_t(int(a.x * kCells) * kCells + int(d * kCells))]++;
    }
    auto chiSquare = [](const std::vector<int>& counts) {
        double expected = double(kPixels) / double(counts.size()), sum = 0.0;
        for (int n : counts) sum += (n - expected) * (n - expected) / expected;
        return sum;
    };
    EXPECT_LT(chiSquare(counts2d), 330.5);
    EXPECT_LT(chiSquare(counts1d), 330.5);
}

TEST(PathSampler, SharedPixelSeedsGiveEachSampleItsOwnSequence) {
    // The tracer's per-pixel seed table is filled by the samples as they go (each reaching a
    // different depth); every sample must still draw exactly what a sampler with a table of its
    // own draws, past the QMC requests into PCG32 too.
    for (uint64_t pixel = 0; pixel < 20; ++pixel) {
        PixelSeeds shared(hashSeed(7, pixel));
        for (uint32_t s = 0; s < 8; ++s) {
            PathSampler a(shared, s);
            PathSampler b(hashSeed(7, pixel), s);
            const uint32_t requests = (s * 5 + uint32_t(pixel)) % 16 + 1;
            for (uint32_t r = 0; r < requests; ++r) {
                if (r % 3 == 1) {
                    ASSERT_EQ(a.next1D(), b.next1D()) << pixel << " " << s << " " << r;
                } else if (r % 3 == 2) {
                    ASSERT_EQ(a.next2DBits(), b.next2DBits()) << pixel << " " << s << " " << r;
                } else {
                    ASSERT_EQ(a.next2D(), b.next2D()) << pixel << " " << s << " " << r;
                }
            }
            ASSERT_EQ(a.nextIndependent(), b.nextIndependent()) << pixel << " " << s;
        }
    }
}

TEST(PathSampler, SampleBlocksGiveEachSampleItsOwnSequence) {
    // The tracer's runs compute a request's points for all their samples at once (vectorized)
    // the first time one sample asks; each sample must still draw exactly what a lone sampler
    // draws, whatever the run's length and first index, the order its samples go in and how far
    // each one reaches (past the QMC requests into PCG32 too).
    const uint32_t firsts[] = {0u, 5u, 64u, 1000u, (1u << 20) + 3u, 0xFFFFFF00u};
    const int counts[] = {1, 7, 8, 9, 31, 64};
    for (uint32_t first : firsts) {
        for (int count : counts) {
            const uint64_t pixel = first + uint64_t(count);
            PixelSeeds seeds(hashSeed(11, pixel));
            SampleBlock run(seeds, first, count);
            // Odd samples first, then even ones: a later sample may find its points computed.
            for (int pass = 0; pass < 2; ++pass) {
                for (int lane = 1 - pass; lane < count; lane += 2) {
                    const uint32_t s = first + uint32_t(lane);
                    PathSampler a(run, lane);
                    PathSampler b(hashSeed(11, pixel), s);
                    const uint32_t requests = (uint32_t(lane) * 7u + first) % 15u + 1u;
                    for (uint32_t r = 0; r < requests; ++r) {
                        if (r % 4 == 3) {
                            ASSERT_EQ(a.next1D(), b.next1D()) << first << " " << lane << " " << r;
                        } else {
                            ASSERT_EQ(a.next2D(), b.next2D()) << first << " " << lane << " " << r;
                        }
                    }
                    ASSERT_EQ(a.nextIndependent(), b.nextIndependent()) << first << " " << lane;
                }
            }
        }
    }
}

TEST(PathSampler, ReversedBytesAreReverseBits) {
    Pcg32 rng(3);
    for (int i = 0; i < 100000; ++i) {
        uint32_t x = rng.nextUint();
        ASSERT_EQ(sobol::reversedToFloat(x), sobol::toFloat(sobol::reverseBits(x))) << x;
    }
    EXPECT_EQ(sobol::reversedToFloat(0u), 0.0f);
    EXPECT_EQ(sobol::reversedToFloat(1u), 0.5f);
    // Only the low 24 bits reach the float: all of them, once each (0.1 s).
    for (uint32_t x = 0; x < (1u << 24); ++x)
        if (sobol::reversedToFloat(x) != sobol::toFloat(sobol::reverseBits(x))) FAIL() << x;
}

// The byte tables are the two linear maps exactly: every byte value at every position (the
// tables' own entries) and random words (their XOR combinations).
TEST(PathSampler, IndexAndDimension1TablesAreTheBitChains) {
    auto check = [](uint32_t y) {
        const sobol::IndexAndDimension1 both = sobol::reversedWithDimension1(y);
        ASSERT_EQ(both.index, sobol::reverseBits(y)) << y;
        ASSERT_EQ(both.dimension1, sobol::dimension1Unreversed(sobol::reverseBits(y))) << y;
        ASSERT_EQ(sobol::reverseBitsByTable(y), sobol::reverseBits(y)) << y;
    };
    for (uint32_t k = 0; k < 4; ++k)
        for (uint32_t b = 0; b < 256; ++b) check(b << (8u * k));
    Pcg32 rng(5);
    for (int i = 0; i < 100000; ++i) check(rng.nextUint());
    check(0xFFFFFFFFu);
}

}  // namespace
}  // namespace pbr::test
