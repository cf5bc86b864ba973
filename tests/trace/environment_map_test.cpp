// The environment sampler: its density integrates to 1, matches what sample() reports, and
// light-sampled estimates of the map's integral agree with uniform sphere sampling.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "trace/environment_map.h"
#include "trace_test_util.h"

namespace pbr::test {
namespace {

TEST(EnvironmentMap, DensityIsNormalisedAndConsistent) {
    trace::EnvironmentMap map(sunSkyEnvironment());
    Pcg32 rng(1);
    const int n = 200000;
    double pdfIntegral = 0.0, uniformIntegral = 0.0, sampledIntegral = 0.0, sampledSq = 0.0,
           uniformSq = 0.0;
    int mismatches = 0;
    for (int i = 0; i < n; ++i) {
        glm::vec3 d = uniformSphere(rng.nextFloat(), rng.nextFloat());
        double l = double(shading::luminance(map.lookup(d))) * 4.0 * double(shading::PI);
        pdfIntegral += double(map.pdf(d)) * 4.0 * double(shading::PI);
        uniformIntegral += l;
        uniformSq += l * l;
        trace::EnvironmentSample s = map.sample(glm::vec2(rng.nextFloat(), rng.nextFloat()));
        ASSERT_GT(s.pdf, 0.0f);
        double e = double(shading::luminance(s.radiance)) / double(s.pdf);
        sampledIntegral += e;
        sampledSq += e * e;
        float pdfAgain = map.pdf(s.direction);
        if (std::abs(pdfAgain - s.pdf) > 1e-4f * s.pdf) ++mismatches;
    }
    pdfIntegral /= n;
    uniformIntegral /= n;
    sampledIntegral /= n;
    double seUniform = std::sqrt((uniformSq / n - uniformIntegral * uniformIntegral) / n);
    double seSampled = std::sqrt((sampledSq / n - sampledIntegral * sampledIntegral) / n);
    // Uniform estimate of integral pdf = 1; the pdf's spread makes its error ~1% at 2e5 samples
    // (the sun's texels are 1000x denser than the sky's): measured 1.00x.
    EXPECT_NEAR(pdfIntegral, 1.0, 0.03);
    EXPECT_NEAR(sampledIntegral, uniformIntegral,
                4.0 * std::sqrt(seUniform * seUniform + seSampled * seSampled));
    // Importance sampling must beat uniform sampling by far on a map with a sun.
    EXPECT_LT(seSampled, 0.25 * seUniform);
    // pdf(direction of a sample) is the density sample() reported, up to texel-edge rounding
    // (uv -> direction -> uv may land in the neighbouring texel): measured MISMATCH of 2e5.
    EXPECT_LT(mismatches, n / 1000) << "pdf(sample.direction) differs from sample.pdf";
    std::printf("pdf integral %.5f, mismatches %d, se sampled/uniform %.4g\n", pdfIntegral,
                mismatches, seSampled / seUniform);
}

// sampleDirection turns the cell centre's tabled angles by the offset inside the cell
// (angle-sum identities, no sin/cos call) on grids of at least 16 x 8 cells, and takes
// equirectDirectionFromUv on smaller ones: either way the direction is that of the uv it reports,
// a unit vector, with the density pdf() gives it.
TEST(EnvironmentMap, SampledDirectionIsTheDirectionOfItsUv) {
    const int sizes[][2] = {{512, 256}, {16, 8}, {8, 4}, {1024, 9}};
    for (const auto& size : sizes) {
        Image img(size[0], size[1]);
        for (int y = 0; y < size[1]; ++y)
            for (int x = 0; x < size[0]; ++x)
                img.at(x, y) = glm::vec4(1.0f + float((x * 7 + y * 3) % 5), 1.0f, 1.0f, 1.0f);
        trace::EnvironmentMap map(img);
        Pcg32 rng(7);
        double maxError = 0.0, maxLength = 0.0;
        int mismatches = 0, count = 0;
        for (int i = 0; i < 100000; ++i) {
            trace::EnvironmentSample s = map.sample(glm::vec2(rng.nextFloat(), rng.nextFloat()));
            if (!(s.pdf > 0.0f)) continue;
            ++count;
            glm::vec3 expected = shading::equirectDirectionFromUv(s.uv);
            maxError = std::max(maxError, double(glm::length(s.direction - expected)));
            maxLength = std::max(maxLength, std::abs(double(glm::length(s.direction)) - 1.0));
            if (std::abs(map.pdf(s.direction) - s.pdf) > 1e-4f * s.pdf) ++mismatches;
        }
        // Measured: direction within 5e-7 of equirectDirectionFromUv (a few float ulps; libm's
        // sin and cos are ~1 ulp off themselves), unit length within 2.4e-7; pdf(direction)
        // differs from the reported density on 0-12 of the 1e5 samples, those whose direction
        // rounds across a cell edge into a neighbour of another density (as in the test above;
        // 0-3 at one cell per texel, before the density's grid had 4x the edges per axis);
        // the limit 40 is about 3x the worst measured.
        EXPECT_LT(maxError, 1e-6) << size[0] << "x" << size[1];
        EXPECT_LT(maxLength, 1e-6) << size[0] << "x" << size[1];
        EXPECT_LE(mismatches, 40) << size[0] << "x" << size[1];
        std::printf("%dx%d: direction %.3g, length %.3g, density mismatches %d of %d\n", size[0],
                    size[1], maxError, maxLength, mismatches, count);
    }
}

// The CDF inversion (environment_map.h): monotone in each coordinate of the 2D point (the
// sampler's stratification carries over), never draws a texel of weight 0, and keeps a density
// > 0 for a texel 1e-12 as bright as the rest, whose interval a float CDF ending near 1 (spacing
// 6e-8) would round to nothing.
TEST(EnvironmentMap, CdfInversionIsMonotoneAndSkipsBlackTexels) {
    const int w = 16, h = 8;
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Columns 0-3 black: the (1/8, 3/4, 1/8) filter leaves columns 1 and 2 at weight 0.
            float value = x < 4 ? 0.0f : 1.0f + float((x * 5 + y * 3) % 7);
            if (y >= h - 3) value *= 1e-12f;  // the filter reaches one row: rows 6, 7 stay dim
            img.at(x, y) = glm::vec4(value, value, value, 1.0f);
        }
    trace::EnvironmentMap map(img);
    const int grid = 512;
    int blackDraws = 0, monotoneBreaks = 0, lastRowDraws = 0;
    for (int j = 0; j < grid; ++j) {
        float previousU = -1.0f;
        for (int i = 0; i < grid; ++i) {
            glm::vec2 u((float(i) + 0.5f) / float(grid), (float(j) + 0.5f) / float(grid));
            trace::EnvironmentSample s = map.sample(u);
            ASSERT_GT(s.pdf, 0.0f);
            int x = int(s.uv.x * float(w));
            if (x == 1 || x == 2) ++blackDraws;
            if (s.uv.x < previousU) ++monotoneBreaks;
            previousU = s.uv.x;
            if (int(s.uv.y * float(h)) == h - 1) ++lastRowDraws;
        }
    }
    EXPECT_EQ(blackDraws, 0);
    EXPECT_EQ(monotoneBreaks, 0);
    // The dim row's probability is ~1e-13: no grid point lands there, but its density is > 0.
    EXPECT_EQ(lastRowDraws, 0);
    glm::vec3 dim = shading::equirectDirectionFromUv(glm::vec2(8.5f / float(w), 7.5f / float(h)));
    EXPECT_GT(map.pdf(dim), 0.0f);
    // Along y at a fixed x the row (and v) never decreases either.
    float previousV = -1.0f;
    for (int j = 0; j < grid; ++j) {
        trace::EnvironmentSample s = map.sample(glm::vec2(0.7f, (float(j) + 0.5f) / float(grid)));
        EXPECT_GE(s.uv.y, previousV);
        previousV = s.uv.y;
    }
}

// A w x h map with sharp edges, where the cells of one texel differ most: a grey pattern, a bright
// 2 x 1 texel patch, black columns blackFirst..blackLast and a dim row dimRow (none if outside).
Image sharpEdgedMap(int w, int h, int blackFirst, int blackLast, int dimRow) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float value = 0.1f + 0.05f * float((x * 3 + y * 5) % 4);
            if (x >= 6 && x <= 7 && y == 3) value = 40.0f;
            if (x >= blackFirst && x <= blackLast) value = 0.0f;
            if (y == dimRow) value *= 1e-3f;
            img.at(x, y) = glm::vec4(value, value, value, 1.0f);
        }
    return img;
}

// A density per unit solid angle at direction d as a density per unit uv: times 2 pi^2
// sin(theta) (equirect.glsl).
double densityPerUv(float pdf, glm::vec3 d) {
    float sinTheta = std::sqrt(d.x * d.x + d.z * d.z);
    return double(pdf) * 2.0 * double(shading::PI) * double(shading::PI) * double(sinTheta);
}

// The two-level draw (a texel by its CDFs, then a cell of it by the cells' quantized weights)
// draws every cell as often as its density says: counts of 2e6 draws per cell against
// N pdf_uv / (cellsX cellsY), on a map with sharp edges (a bright 2 x 1 texel patch, black
// columns, a dim band), where the cells of one texel differ most. Cells of density 0 are never
// drawn; every cell expected 20 or more times is within 5 standard deviations of its count
// (measured: 1640 such cells, worst 3.26, about the largest of that many normal deviates).
// The same on maps wide enough for 2 x 2 and 1 x 1 cells per texel, whose records pad their
// prefix sums past the k used (measured: 26325 checked cells, worst 3.99; 8190, worst 3.52).
void expectCellsDrawnAsOftenAsTheirDensity(int w, int h, int cellsPerTexel, int minChecked) {
    SCOPED_TRACE(testing::Message() << w << " x " << h << " texels");
    trace::EnvironmentMap map(sharpEdgedMap(w, h, 11, 12, 7));
    const int cx = map.cellsX(), cy = map.cellsY();
    // 4 x 4 cells per texel on maps up to 512 texels wide, 2 x 2 up to 1024, then 1 x 1.
    ASSERT_EQ(cx, cellsPerTexel * w);
    std::vector<int> counts(size_t(cx) * size_t(cy), 0);
    Pcg32 rng(11);
    const int n = 2000000;
    for (int i = 0; i < n; ++i) {
        trace::EnvironmentSample s =
            map.sampleDirection(glm::vec2(rng.nextFloat(), rng.nextFloat()));
        ASSERT_GT(s.pdf, 0.0f);
        int x = std::min(int(s.uv.x * float(cx)), cx - 1);
        int y = std::min(int(s.uv.y * float(cy)), cy - 1);
        ++counts[size_t(y) * size_t(cx) + size_t(x)];
    }
    double worst = 0.0;
    int zeroDensityDraws = 0, checked = 0;
    for (int y = 0; y < cy; ++y)
        for (int x = 0; x < cx; ++x) {
            glm::vec2 uv((float(x) + 0.5f) / float(cx), (float(y) + 0.5f) / float(cy));
            glm::vec3 d = shading::equirectDirectionFromUv(uv);
            double pdfUv = densityPerUv(map.pdf(d), d);
            double expected = double(n) * pdfUv / double(cx * cy);
            int count = counts[size_t(y) * size_t(cx) + size_t(x)];
            if (pdfUv == 0.0) {
                zeroDensityDraws += count;
                continue;
            }
            if (expected < 20.0) continue;
            ++checked;
            worst = std::max(worst, std::abs(double(count) - expected) / std::sqrt(expected));
        }
    EXPECT_EQ(zeroDensityDraws, 0);
    EXPECT_GT(checked, minChecked);
    EXPECT_LT(worst, 5.0);
    std::printf("%d x %d texels: cells checked %d, worst %.2f sigma\n", w, h, checked, worst);
}

TEST(EnvironmentMap, CellsAreDrawnAsOftenAsTheirDensity) {
    expectCellsDrawnAsOftenAsTheirDensity(16, 8, 4, 1000);
    expectCellsDrawnAsOftenAsTheirDensity(1024, 8, 2, 10000);
    expectCellsDrawnAsOftenAsTheirDensity(2048, 4, 1, 4000);
}

// The MIS density (misDensityUv) is the texel average of the exact density: at each texel
// centre, times the solid angle per uv there, it equals the mean over the texel's cells of pdf()
// at the cell centres times theirs (1e-5 relative: measured 1.2e-7, float rounding of the two
// products), and it is 0 exactly on the texels every cell of which has density 0 (the inner two
// of four black columns: the outer two take light from their neighbours through the bilinear
// filter), on a map with sharp edges like the cell test's.
TEST(EnvironmentMap, MisDensityIsTheTexelAverageOfTheDensity) {
    const int w = 16, h = 8;
    trace::EnvironmentMap map(sharpEdgedMap(w, h, 10, 13, -1));
    const int k = map.cellsX() / w;
    double worst = 0.0;
    int zeroTexels = 0;
    for (int ty = 0; ty < h; ++ty)
        for (int tx = 0; tx < w; ++tx) {
            double mean = 0.0;
            for (int i = 0; i < k; ++i)
                for (int j = 0; j < k; ++j) {
                    glm::vec2 uv((float(tx * k + j) + 0.5f) / float(map.cellsX()),
                                 (float(ty * k + i) + 0.5f) / float(map.cellsY()));
                    glm::vec3 d = shading::equirectDirectionFromUv(uv);
                    mean += densityPerUv(map.pdf(d), d) / double(k * k);
                }
            glm::vec2 centre((float(tx) + 0.5f) / float(w), (float(ty) + 0.5f) / float(h));
            glm::vec3 d = shading::equirectDirectionFromUv(centre);
            double mis =
                densityPerUv(map.misDensityUv(centre, std::sqrt(d.x * d.x + d.z * d.z)), d);
            if (mean == 0.0) {
                EXPECT_EQ(mis, 0.0) << "texel " << tx << ", " << ty;
                ++zeroTexels;
                continue;
            }
            EXPECT_GT(mis, 0.0) << "texel " << tx << ", " << ty;
            worst = std::max(worst, std::abs(mis - mean) / mean);
        }
    EXPECT_EQ(zeroTexels, 2 * h);  // columns 11 and 12
    EXPECT_LT(worst, 1e-5);
    std::printf("misDensityUv against the texel mean: worst %.2g relative\n", worst);
}

TEST(EnvironmentMap, BlackMapHasNoSamples) {
    trace::EnvironmentMap map(constantEnvironment(0.0f));
    trace::EnvironmentSample s = map.sample(glm::vec2(0.5f, 0.5f));
    EXPECT_EQ(s.pdf, 0.0f);
    EXPECT_EQ(map.pdf(glm::vec3(0, 1, 0)), 0.0f);
}

TEST(EnvironmentMap, BilinearLookupWrapsInUAndClampsInV) {
    // Texel values = column index: just across the seam (u = 0) the lookup blends the last and
    // the first column half and half; above the top texel centre it clamps to row 0.
    Image img(8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) img.at(x, y) = glm::vec4(float(x), float(y), 0.0f, 1.0f);
    trace::EnvironmentMap map(img);
    glm::vec3 seam = map.lookupUv(glm::vec2(0.0f, 0.5f));
    EXPECT_NEAR(seam.x, 3.5f, 1e-5f);  // (7 + 0) / 2
    glm::vec3 top = map.lookupUv(glm::vec2(0.5f / 8.0f, 0.0f));
    EXPECT_NEAR(top.x, 0.0f, 1e-5f);
    EXPECT_NEAR(top.y, 0.0f, 1e-5f);
    glm::vec3 centre = map.lookupUv(glm::vec2(2.5f / 8.0f, 1.5f / 4.0f));
    EXPECT_NEAR(centre.x, 2.0f, 1e-5f);
    EXPECT_NEAR(centre.y, 1.0f, 1e-5f);
}

TEST(EnvironmentMap, NanAndHugeUvGiveFiniteTexels) {
    // int(NaN) and int(2^40) are undefined behaviour (C++ [conv.fpint]); before the guard a NaN
    // uv read far outside the texels. Texel values = column + 10 row, so the expected texel is
    // readable from the value.
    Image img(8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) img.at(x, y) = glm::vec4(float(x + 10 * y), 0.0f, 0.0f, 1.0f);
    trace::EnvironmentMap map(img);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    auto finite = [](glm::vec3 v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    // NaN or infinite u takes column 0; NaN v takes row 0, +inf v the last row.
    EXPECT_EQ(map.lookupUv(glm::vec2(nan, nan)).x, 0.0f);
    EXPECT_EQ(map.lookupUv(glm::vec2(inf, 0.5f / 4.0f)).x, 0.0f);
    EXPECT_EQ(map.lookupUv(glm::vec2(-inf, nan)).x, 0.0f);
    EXPECT_EQ(map.lookupUv(glm::vec2(nan, inf)).x, 30.0f);
    // |fx| >= 2^31 (was int overflow): u = +-2^37 gives fx = +-2^40 (the -0.5 rounds away), a
    // multiple of 8: column 0. 2^23 <= fx < 2^31 (the old integer path, unchanged): u = 2^21
    // gives fx = 2^24, column 0; u = (2^24 + 4) / 8 gives fx = 2^24 + 4 (the -0.5 rounds away),
    // column 4.
    EXPECT_EQ(map.lookupUv(glm::vec2(137438953472.0f, 0.0f)).x, 0.0f);
    EXPECT_EQ(map.lookupUv(glm::vec2(-137438953472.0f, 0.0f)).x, 0.0f);
    EXPECT_EQ(map.lookupUv(glm::vec2(2097152.0f, 0.0f)).x, 0.0f);
    EXPECT_EQ(map.lookupUv(glm::vec2(2097152.5f, 0.0f)).x, 4.0f);
    for (float u : {nan, inf, -inf, 1e30f, -1e30f, 3e9f, -3e9f})
        for (float v : {nan, inf, -inf, 0.5f, 1e30f, -1e30f})
            EXPECT_TRUE(finite(map.lookupUv(glm::vec2(u, v)))) << u << " " << v;
}

}  // namespace
}  // namespace pbr::test
