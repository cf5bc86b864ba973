// FLIP against the properties its papers state (Andersson et al. 2020, HPG; 2021, EG / RTG II):
// identical images give exactly 0, every error lies in [0, 1], a larger colour difference gives a
// larger error, and for uniform images (no features, CSF filtering is the identity) the error is
// the redistributed Hunt-adjusted HyAB distance, computed here independently by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/rng.h"
#include "diff/flip.h"
#include "diff/flip_color.h"
#include "diff/flip_filter.h"

namespace pbr::diff {
namespace {

Image uniform(int w, int h, float v) {
    return Image(w, h, glm::vec4(v, v, v, 1.0f));
}

Image noise(int w, int h, uint64_t seed, float scale) {
    Pcg32 rng(seed);
    Image img(w, h);
    for (glm::vec4& p : img.pixels)
        p = glm::vec4(scale * rng.nextFloat(), scale * rng.nextFloat(), scale * rng.nextFloat(),
                      1.0f);
    return img;
}

double mean(const std::vector<float>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

TEST(FlipObserver, DefaultPixelsPerDegree) {
    // 0.7 m * 3840 px / 0.7 m * pi / 180 = 67.0206 (FLIP's default observer).
    EXPECT_NEAR(defaultPixelsPerDegree(), 67.0206f, 1e-3f);
}

TEST(FlipColor, WhiteAndMaximumDistance) {
    EXPECT_NEAR(linearRgbToXyz(glm::vec3(1.0f)).y, 1.0f, 1e-6f);
    glm::vec3 white = xyzToLab(linearRgbToXyz(glm::vec3(1.0f)));
    EXPECT_NEAR(white.x, 100.0f, 1e-3f);
    EXPECT_NEAR(white.y, 0.0f, 1e-3f);
    EXPECT_NEAR(white.z, 0.0f, 1e-3f);
    glm::vec3 v(0.2f, 0.5f, 0.9f);
    glm::vec3 back = xyzToLinearRgb(ycxczToXyz(xyzToYcxcz(linearRgbToXyz(v))));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back[c], v[c], 1e-5f);
    // Hunt-adjusted HyAB(green, blue), computed in double in Python from the same definitions:
    // 203.30165; float round-off measured below 2e-3.
    EXPECT_NEAR(flipMaxHyab(), 203.30165f, 0.01f);
}

TEST(FlipFilter, KernelsAreNormalised) {
    for (CsfChannel ch : {CsfChannel::Achromatic, CsfChannel::RedGreen, CsfChannel::BlueYellow}) {
        double sum = 0.0;
        for (const SeparableKernel& k : csfKernel(ch, 67.02f)) {
            double h = std::accumulate(k.horizontal.begin(), k.horizontal.end(), 0.0);
            double v = std::accumulate(k.vertical.begin(), k.vertical.end(), 0.0);
            sum += h * v;
            // r = ceil(3 sqrt(0.04 / (2 pi^2)) 67.02) = 10 -> 21 taps.
            EXPECT_EQ(k.horizontal.size(), 21u);
        }
        EXPECT_NEAR(sum, 1.0, 1e-5);
    }
    for (const SeparableKernel& k : {edgeKernelX(67.02f), pointKernelX(67.02f)}) {
        double positive = 0.0, negative = 0.0;
        for (float h : k.horizontal)
            for (float g : k.vertical) (h * g > 0.0f ? positive : negative) += h * g;
        EXPECT_NEAR(positive, 1.0, 1e-5);
        EXPECT_NEAR(negative, -1.0, 1e-5);
        EXPECT_EQ(k.horizontal.size(), 19u);  // sd = 0.041 * 67.02 = 2.75, r = ceil(8.24) = 9
    }
}

TEST(LdrFlip, IdenticalImagesGiveExactlyZero) {
    Image img = noise(40, 30, 7, 1.0f);
    std::vector<float> map = ldrFlip(img, img, defaultPixelsPerDegree());
    ASSERT_EQ(map.size(), img.pixels.size());
    for (float e : map) ASSERT_EQ(e, 0.0f);
}

TEST(LdrFlip, ErrorsLieInUnitInterval) {
    Image a = noise(48, 48, 1, 1.0f), b = noise(48, 48, 2, 1.0f);
    std::vector<float> map = ldrFlip(a, b, defaultPixelsPerDegree());
    for (float e : map) {
        ASSERT_GE(e, 0.0f);
        ASSERT_LE(e, 1.0f);
    }
    EXPECT_GT(mean(map), 0.1);  // unrelated noise images differ a lot (measured 0.47)
}

TEST(LdrFlip, UniformImagesMatchHandComputedColourError) {
    // Uniform images: the normalised CSF filters return the image itself and the feature detectors
    // (zero-mean) return 0, so FLIP = redistribute(HyAB(hunt(lab(a)), hunt(lab(b)))^0.7).
    // Expected values from an independent double-precision Python evaluation of FLIP's equations.
    const float ppd = defaultPixelsPerDegree();
    std::vector<float> bw = ldrFlip(uniform(24, 24, 0.0f), uniform(24, 24, 1.0f), ppd);
    // Black vs white: 0.96738 ("close to 1"; HyAB = 100 lies above the p_c knee of c_max^0.7).
    for (float e : bw) ASSERT_NEAR(e, 0.96738f, 2e-4f);
    std::vector<float> gray = ldrFlip(uniform(24, 24, 0.5f), uniform(24, 24, 0.6f), ppd);
    for (float e : gray) ASSERT_NEAR(e, 0.196215f, 2e-4f);
}

TEST(LdrFlip, LargerColourOffsetGivesLargerError) {
    const float ppd = defaultPixelsPerDegree();
    Image ref = noise(32, 32, 3, 0.5f);
    double previous = 0.0;
    for (float offset : {0.02f, 0.05f, 0.1f, 0.2f, 0.4f}) {
        Image test = ref;
        for (glm::vec4& p : test.pixels) p.x += offset;  // a red shift over a textured image
        double m = mean(ldrFlip(ref, test, ppd));
        EXPECT_GT(m, previous) << "offset " << offset;
        previous = m;
    }
}

TEST(LdrFlip, HighFrequencyDetailFadesWithViewingDistance) {
    // The CSFs and the feature detectors are both scaled by pixels per degree (sec. 3): seen from
    // farther away (more pixels per degree) a one-pixel checkerboard blends into its mean grey, so
    // its FLIP against that grey must fall as ppd grows. The property is about the pattern, not
    // the image border: clamp-to-edge borders (as in the reference implementation) repeat the edge
    // pixel, which unbalances the checkerboard wherever a kernel reaches past the border, and at
    // 150 ppd the kernels are 43 (CSF) and 39 (feature) taps wide. So the image is large enough
    // to have an interior, and the mean is taken only over pixels no kernel sees the border from.
    const int size = 112;
    Image checker(size, size), grey = uniform(size, size, 0.5f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float v = ((x + y) % 2) ? 1.0f : 0.0f;
            checker.at(x, y) = glm::vec4(v, v, v, 1.0f);
        }
    const float ppds[] = {2.0f, 8.0f, 30.0f, 67.0f, 150.0f};
    // The widest support at the largest ppd, from the kernels themselves.
    const int margin =
        static_cast<int>(std::max(csfKernel(CsfChannel::BlueYellow, 150.0f)[0].horizontal.size(),
                                  edgeKernelX(150.0f).horizontal.size()) /
                         2);
    ASSERT_LT(2 * margin, size - 16);
    // Linear 0/1 average to 0.5 in linear light, which is what grey holds. Measured interior
    // means: 1.0 (2 ppd), 0.9936 (8), 0.376 (30), 0.00105 (67), 0 (150 ppd).
    double previous = 2.0;
    for (float ppd : ppds) {
        std::vector<float> map = ldrFlip(checker, grey, ppd);
        double sum = 0.0;
        int count = 0;
        for (int y = margin; y < size - margin; ++y)
            for (int x = margin; x < size - margin; ++x, ++count)
                sum += map[static_cast<size_t>(y) * size + x];
        double m = sum / count;
        EXPECT_LT(m, previous) << "ppd " << ppd;
        previous = m;
    }
    // From far enough away the pattern is invisible: the CSF-filtered checkerboard is the 0.5
    // grey itself and the colour error vanishes (measured exactly 0 at 150 ppd; bound 1e-4 leaves
    // room for float round-off in other compilers' filter sums).
    EXPECT_LT(previous, 1e-4);
}

TEST(HdrFlip, IdenticalGivesZeroAndExposureOffsetGrows) {
    Image ref = noise(32, 32, 11, 4.0f);
    ExposureRange range = hdrFlipExposureRange(ref, {});
    EXPECT_LT(range.start, range.stop);
    EXPECT_GE(range.count, 2);
    std::vector<float> same = hdrFlip(ref, ref, defaultPixelsPerDegree(), range);
    for (float e : same) ASSERT_EQ(e, 0.0f);
    double previous = 0.0;
    for (float stops : {0.25f, 0.5f, 1.0f, 2.0f}) {
        Image test = ref;
        for (glm::vec4& p : test.pixels) p = glm::vec4(glm::vec3(p) * std::exp2(stops), 1.0f);
        std::vector<float> map = hdrFlip(ref, test, defaultPixelsPerDegree(), range);
        for (float e : map) ASSERT_TRUE(e >= 0.0f && e <= 1.0f);
        double m = mean(map);
        EXPECT_GT(m, previous) << stops << " stops";
        previous = m;
    }
}

TEST(HdrFlip, IsThePerPixelMaximumOfLdrFlipOverTheExposures) {
    // EG 2021 sec. 4: HDR-FLIP = max over the exposures of LDR-FLIP of the exposed,
    // ACES-tone-mapped pair. Checked against ldrFlip() of images tone mapped here, exposure by
    // exposure.
    Image ref = noise(24, 24, 21, 6.0f), test = noise(24, 24, 22, 6.0f);
    ExposureRange range = hdrFlipExposureRange(ref, {});
    ASSERT_GE(range.count, 2);
    std::vector<float> hdr = hdrFlip(ref, test, defaultPixelsPerDegree(), range);
    std::vector<float> expected(hdr.size(), 0.0f);
    for (int e = 0; e < range.count; ++e) {
        float ev = range.start + static_cast<float>(e) * (range.stop - range.start) /
                                     static_cast<float>(range.count - 1);
        Image a = ref, b = test;
        for (Image* img : {&a, &b})
            for (glm::vec4& p : img->pixels)
                for (int c = 0; c < 3; ++c) p[c] = hdrFlipToneMap(std::exp2(ev) * p[c]);
        std::vector<float> ldr = ldrFlip(a, b, defaultPixelsPerDegree());
        for (size_t i = 0; i < ldr.size(); ++i) expected[i] = std::max(expected[i], ldr[i]);
    }
    // Same float operations in the same order: equal up to exp2 of a differently rounded EV
    // (measured max difference 0).
    for (size_t i = 0; i < hdr.size(); ++i) ASSERT_NEAR(hdr[i], expected[i], 1e-5f) << i;
}

TEST(HdrFlip, ExposureRangeFollowsTheReference) {
    // t(x_85) = 0.85 for the tone curve; start = log2(x_85 / Y_max), stop = log2(x_85 / Y_median).
    Image ref(4, 1);
    const float lum[4] = {0.1f, 0.2f, 0.4f, 8.0f};  // grey pixels: luminance = value
    for (int x = 0; x < 4; ++x) ref.at(x, 0) = glm::vec4(lum[x], lum[x], lum[x], 1.0f);
    ExposureRange range = hdrFlipExposureRange(ref, {});
    float x85 = std::exp2(range.start) * 8.0f;
    EXPECT_NEAR(hdrFlipToneMap(x85), 0.85f, 1e-5f);
    // Median of {0.1, 0.2, 0.4, 8} taken as the upper middle element 0.4.
    EXPECT_NEAR(range.stop, std::log2(x85 / 0.4f), 1e-4f);
    EXPECT_EQ(range.count, static_cast<int>(std::ceil(range.stop - range.start)));
    // The mask restricts the statistics: only the dim pixels.
    ExposureRange masked = hdrFlipExposureRange(ref, {1, 1, 1, 0});
    EXPECT_NEAR(masked.start, std::log2(x85 / 0.4f), 1e-4f);
}

}  // namespace
}  // namespace pbr::diff
