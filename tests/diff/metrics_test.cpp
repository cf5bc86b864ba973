// RMSE, PSNR, relMAE, max error, the mask and the pass/warn/fail verdict on tiny images whose
// values are computed by hand (the arithmetic is written next to each expectation).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/shading.h"
#include "diff/diff_metrics.h"

namespace pbr::diff {
namespace {

// IEC 61966-2-1 encode, written out here so that the expected PSNR does not lean on the code
// under test.
double srgb(double c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

DiffSettings linearSettings() {
    DiffSettings s;
    s.tonemap = shading::TONEMAP_LINEAR;
    return s;
}

// ref  = [(0.5, 0.5, 0.5), (1, 0, 0)]
// test = [(0.6, 0.5, 0.5), (1, 0, 0.2)]
void tinyPair(Image& test, Image& ref) {
    ref = Image(2, 1, glm::vec4(1.0f));
    test = ref;
    ref.at(0, 0) = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    ref.at(1, 0) = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
    test.at(0, 0) = glm::vec4(0.6f, 0.5f, 0.5f, 1.0f);
    test.at(1, 0) = glm::vec4(1.0f, 0.0f, 0.2f, 1.0f);
}

TEST(DiffMetrics, HandComputedTinyImage) {
    Image test, ref;
    tinyPair(test, ref);
    DiffReport r = compareImages(test, ref, linearSettings());
    EXPECT_EQ(r.coveredPixels, 2u);
    // RMSE = sqrt((0.1^2 + 0.2^2) / 6) = sqrt(0.05 / 6) = 0.0912871
    EXPECT_NEAR(r.rmse, 0.0912871, 1e-6);
    // relMAE = (0.1 + 0.2) / (0.5 * 3 + 1) = 0.3 / 2.5 = 0.12
    EXPECT_NEAR(r.relMae, 0.12, 1e-6);
    // max |t - r| = 0.2, in pixel (1, 0)
    EXPECT_NEAR(r.maxError, 0.2, 1e-6);
    EXPECT_EQ(r.maxErrorX, 1);
    EXPECT_EQ(r.maxErrorY, 0);
    // PSNR on the sRGB-encoded images: MSE = ((srgb(0.6) - srgb(0.5))^2 + srgb(0.2)^2) / 6
    // = ((0.797738 - 0.735357)^2 + 0.484529^2) / 6 = 0.0397767 -> 14.0037 dB
    double a = srgb(0.6) - srgb(0.5), b = srgb(0.2);
    double expected = 10.0 * std::log10(6.0 / (a * a + b * b));
    EXPECT_NEAR(expected, 14.0037, 1e-3);
    EXPECT_NEAR(r.psnr, expected, 1e-4);  // float encode vs double: measured 2e-6 dB
}

TEST(DiffMetrics, IdenticalImagesAreAllZero) {
    Image test, ref;
    tinyPair(test, ref);
    DiffReport r = compareImages(ref, ref, linearSettings());
    EXPECT_EQ(r.rmse, 0.0);
    EXPECT_EQ(r.relMae, 0.0);
    EXPECT_EQ(r.maxError, 0.0);
    EXPECT_EQ(r.flipMean, 0.0);
    EXPECT_EQ(r.flipMax, 0.0);
    EXPECT_TRUE(std::isinf(r.psnr));
    EXPECT_EQ(r.percentOverFail, 0.0);
    EXPECT_EQ(r.status, kExitPass);
}

TEST(DiffMetrics, MaskExcludesUncoveredPixels) {
    // Pixel 1 is off the model in the reference (alpha 0) and differs wildly; pixel 0 and 2 match
    // up to 0.1 in red.
    Image ref(3, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    ref.at(1, 0).w = 0.0f;
    Image test = ref;
    test.at(0, 0).x = 0.6f;
    test.at(1, 0) = glm::vec4(50.0f, 0.0f, 0.0f, 1.0f);
    DiffReport masked = compareImages(test, ref, linearSettings());
    EXPECT_EQ(masked.coveredPixels, 2u);
    // relMAE = 0.1 / (2 * 1.5) = 0.0333333; max error 0.1 at (0, 0)
    EXPECT_NEAR(masked.relMae, 0.1 / 3.0, 1e-6);
    EXPECT_NEAR(masked.maxError, 0.1, 1e-6);
    EXPECT_EQ(masked.maxErrorX, 0);
    DiffSettings none = linearSettings();
    none.mask = MaskMode::None;
    DiffReport all = compareImages(test, ref, none);
    EXPECT_EQ(all.coveredPixels, 3u);
    // relMAE = (0.1 + 49.5 + 0.5 + 0.5) / (3 * 1.5) = 50.6 / 4.5
    EXPECT_NEAR(all.relMae, 50.6 / 4.5, 1e-4);
    EXPECT_EQ(all.maxErrorX, 1);

    Image empty = ref;
    for (glm::vec4& p : empty.pixels) p.w = 0.0f;
    EXPECT_THROW(compareImages(test, empty, linearSettings()), Error);
}

TEST(DiffMetrics, SizeMismatchCarriesExitThree) {
    try {
        compareImages(Image(2, 2), Image(3, 2), linearSettings());
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.exitCode(), kExitSizeMismatch);
    }
}

TEST(DiffVerdict, ThresholdsOnTheDecidingMetric) {
    Image test, ref;
    tinyPair(test, ref);
    DiffSettings s = linearSettings();
    s.metric = Metric::RelMae;
    EXPECT_EQ(compareImages(test, ref, s).status, kExitFail);  // no --fail: any difference fails
    s.fail = 0.2;                                              // relMAE 0.12 <= 0.2
    EXPECT_EQ(compareImages(test, ref, s).status, kExitPass);
    s.warn = 0.1;  // 0.12 > 0.1
    EXPECT_EQ(compareImages(test, ref, s).status, kExitWarn);
    s.fail = 0.11;
    EXPECT_EQ(compareImages(test, ref, s).status, kExitFail);

    // PSNR is better when larger: 14.0 dB fails a 20 dB floor and passes a 10 dB one.
    DiffSettings p = linearSettings();
    p.metric = Metric::Psnr;
    p.fail = 20.0;
    EXPECT_EQ(compareImages(test, ref, p).status, kExitFail);
    p.fail = 10.0;
    EXPECT_EQ(compareImages(test, ref, p).status, kExitPass);
    p.failPercent = 1.0;
    EXPECT_THROW(compareImages(test, ref, p), Error);

    // All: FLIP's mean decides.
    DiffSettings f = linearSettings();
    DiffReport r = compareImages(test, ref, f);
    f.fail = r.flipMean + 1e-6;
    EXPECT_EQ(compareImages(test, ref, f).status, kExitPass);
    f.fail = r.flipMean - 1e-6;
    EXPECT_EQ(compareImages(test, ref, f).status, kExitFail);
}

TEST(DiffVerdict, FailPercentCountsPixelsOverThreshold) {
    // 100 pixels, 3 of them off by 0.5 in green: 3 % of pixels have max |t - r| = 0.5 > 0.1.
    Image ref(10, 10, glm::vec4(0.25f, 0.25f, 0.25f, 1.0f)), test = ref;
    for (int x = 0; x < 3; ++x) test.at(x, 4).y = 0.75f;
    DiffSettings s = linearSettings();
    s.metric = Metric::Rmse;
    s.fail = 0.1;
    s.failPercent = 5.0;
    DiffReport r = compareImages(test, ref, s);
    EXPECT_NEAR(r.percentOverFail, 3.0, 1e-9);
    EXPECT_EQ(r.status, kExitPass);  // 3 % <= 5 %
    s.failPercent = 2.0;
    EXPECT_EQ(compareImages(test, ref, s).status, kExitFail);  // 3 % > 2 %
    s.failPercent = 5.0;
    s.warn = 0.1;
    EXPECT_EQ(compareImages(test, ref, s).status, kExitPass);  // warn also by percent: 3 <= 5
    s.failPercent = 2.5;
    s.fail = 0.6;  // no pixel over 0.6, but 3 % over the warn threshold 0.1
    EXPECT_EQ(compareImages(test, ref, s).status, kExitWarn);

    // relMAE pixel errors average to relMAE: mean over pixels of sum_c|d| / (sum|r| / N).
    DiffSettings m = linearSettings();
    m.metric = Metric::RelMae;
    DiffReport rm = compareImages(test, ref, m);
    double sum = 0.0;
    for (float e : rm.pixelError) sum += static_cast<double>(e);
    EXPECT_NEAR(sum / 100.0, rm.relMae, 1e-6);
}

TEST(DiffVerdict, NonFiniteTestPixelsFail) {
    Image ref(4, 4, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), test = ref;
    test.at(2, 2).x = std::nanf("");
    DiffSettings s = linearSettings();
    s.fail = 1.0;
    DiffReport r = compareImages(test, ref, s);
    EXPECT_EQ(r.nonfinitePixels, 1u);
    EXPECT_TRUE(std::isfinite(r.rmse));
    EXPECT_EQ(r.status, kExitFail);
}

}  // namespace
}  // namespace pbr::diff
