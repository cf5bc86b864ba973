// flip.cpp — LDR-FLIP and HDR-FLIP (see flip.h for the papers). Section and equation numbers
// below refer to Andersson et al. 2020 unless they say otherwise.
#include "diff/flip.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/shading.h"
#include "diff/flip_color.h"
#include "diff/flip_filter.h"

namespace pbr::diff {

namespace {

// Exponents and error redistribution of FLIP (sec. 3.1.3 and 3.3).
const float kColorExponent = 0.7f;      // q_c
const float kFeatureExponent = 0.5f;    // q_f
const float kRedistributionPc = 0.4f;   // p_c: share of c_max mapped to [0, p_t]
const float kRedistributionPt = 0.95f;  // p_t

struct Opponent {
    Plane y, cx, cz;   // YCxCz, the space of the CSF filters
    Plane achromatic;  // (Y + 16) / 116, i.e. Y / Y_n: the feature pipeline's input
};

Opponent toOpponent(const std::vector<glm::vec3>& rgb, int width, int height) {
    Opponent o{Plane(width, height), Plane(width, height), Plane(width, height),
               Plane(width, height)};
    for (size_t i = 0; i < rgb.size(); ++i) {
        glm::vec3 c = xyzToYcxcz(linearRgbToXyz(rgb[i]));
        o.y.values[i] = c.x;
        o.cx.values[i] = c.y;
        o.cz.values[i] = c.z;
        o.achromatic.values[i] = (c.x + 16.0f) / 116.0f;
    }
    return o;
}

// Colour pipeline up to the perceptually uniform space (sec. 3.1): CSF-filter each opponent
// channel, clamp to the RGB cube in linear RGB, then Hunt-adjusted CIELAB.
std::vector<glm::vec3> filteredLab(const Opponent& o, float ppd) {
    Plane y = filterPlane(o.y, csfKernel(CsfChannel::Achromatic, ppd));
    Plane cx = filterPlane(o.cx, csfKernel(CsfChannel::RedGreen, ppd));
    Plane cz = filterPlane(o.cz, csfKernel(CsfChannel::BlueYellow, ppd));
    std::vector<glm::vec3> lab(y.values.size());
    for (size_t i = 0; i < lab.size(); ++i) {
        glm::vec3 rgb =
            xyzToLinearRgb(ycxczToXyz(glm::vec3(y.values[i], cx.values[i], cz.values[i])));
        rgb = glm::clamp(rgb, glm::vec3(0.0f), glm::vec3(1.0f));
        lab[i] = huntAdjust(xyzToLab(linearRgbToXyz(rgb)));
    }
    return lab;
}

struct Features {
    std::vector<float> edge, point;  // magnitudes of the x/y detector responses
};

Features detectFeatures(const Plane& achromatic, float ppd) {
    SeparableKernel edgeX = edgeKernelX(ppd), pointX = pointKernelX(ppd);
    Plane ex = filterPlane(achromatic, {edgeX});
    Plane ey = filterPlane(achromatic, {transposed(edgeX)});
    Plane px = filterPlane(achromatic, {pointX});
    Plane py = filterPlane(achromatic, {transposed(pointX)});
    Features f;
    f.edge.resize(ex.values.size());
    f.point.resize(ex.values.size());
    for (size_t i = 0; i < f.edge.size(); ++i) {
        f.edge[i] = std::hypot(ex.values[i], ey.values[i]);
        f.point[i] = std::hypot(px.values[i], py.values[i]);
    }
    return f;
}

// Error redistribution (sec. 3.1.3): [0, p_c c_max) -> [0, p_t) linearly, [p_c c_max, c_max] ->
// [p_t, 1], where both the distance and c_max are raised to q_c.
float redistribute(float poweredDistance, float poweredMax) {
    float knee = kRedistributionPc * poweredMax;
    if (poweredDistance < knee) return kRedistributionPt / knee * poweredDistance;
    return kRedistributionPt +
           (poweredDistance - knee) / (poweredMax - knee) * (1.0f - kRedistributionPt);
}

std::vector<float> ldrFlipLinear(const std::vector<glm::vec3>& reference,
                                 const std::vector<glm::vec3>& test, int width, int height,
                                 float ppd) {
    Opponent ref = toOpponent(reference, width, height);
    Opponent tst = toOpponent(test, width, height);
    std::vector<glm::vec3> refLab = filteredLab(ref, ppd), testLab = filteredLab(tst, ppd);
    Features refFeatures = detectFeatures(ref.achromatic, ppd);
    Features testFeatures = detectFeatures(tst.achromatic, ppd);
    const float poweredMax = std::pow(flipMaxHyab(), kColorExponent);
    const float invSqrt2 = 1.0f / std::sqrt(2.0f);
    std::vector<float> error(reference.size());
    for (size_t i = 0; i < error.size(); ++i) {
        float colorError =
            redistribute(std::pow(hyab(refLab[i], testLab[i]), kColorExponent), poweredMax);
        // Feature difference (eq. 9), normalised to [0, 1] by 1/sqrt(2), then raised to q_f.
        float featureDifference = std::max(std::abs(refFeatures.edge[i] - testFeatures.edge[i]),
                                           std::abs(refFeatures.point[i] - testFeatures.point[i]));
        float featureError = std::pow(invSqrt2 * featureDifference, kFeatureExponent);
        // Final error (eq. 10): features sharpen the colour error by lowering its exponent.
        float e = std::pow(colorError, 1.0f - featureError);
        // Filter round-off can carry either term a hair past its range; FLIP's range is [0, 1].
        error[i] = std::clamp(e, 0.0f, 1.0f);
    }
    return error;
}

// Non-finite values (a broken render) enter FLIP as 0 rather than poisoning the filters; the
// caller counts and reports them.
float finiteOrZero(float v) {
    return std::isfinite(v) ? v : 0.0f;
}

std::vector<glm::vec3> clampedRgb(const Image& image) {
    std::vector<glm::vec3> rgb(image.pixels.size());
    for (size_t i = 0; i < rgb.size(); ++i)
        for (int c = 0; c < 3; ++c)
            rgb[i][c] = std::clamp(finiteOrZero(image.pixels[i][c]), 0.0f, 1.0f);
    return rgb;
}

void requireSameSize(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
        throw std::invalid_argument("FLIP: the images differ in size");
}

// Coefficients of the rational tone curve t(x) = (k0 x^2 + k1 x + k2) / (k3 x^2 + k4 x + k5):
// Narkowicz 2016 ACES fit (2.51, 0.03, 2.43, 0.59, 0.14) with the 0.6 pre-exposure cancelled, as
// HDR-FLIP specifies (EG 2021 sec. 4.1).
const double kTone[6] = {0.6 * 0.6 * 2.51, 0.6 * 0.03, 0.0, 0.6 * 0.6 * 2.43, 0.6 * 0.59, 0.14};

// The input x where t(x) = target: the positive root of (k0 - k3 t) x^2 + (k1 - k4 t) x +
// (k2 - k5 t) = 0.
double toneInverse(double target) {
    double c0 = (kTone[1] - kTone[4] * target) / (kTone[0] - kTone[3] * target);
    double c1 = (kTone[2] - kTone[5] * target) / (kTone[0] - kTone[3] * target);
    return -0.5 * c0 + std::sqrt(0.25 * c0 * c0 - c1);
}

}  // namespace

float pixelsPerDegree(float distanceM, float widthM, float resolutionX) {
    return distanceM * (resolutionX / widthM) * (shading::PI / 180.0f);
}

float defaultPixelsPerDegree() {
    return pixelsPerDegree(0.7f, 0.7f, 3840.0f);
}

std::vector<float> ldrFlip(const Image& reference, const Image& test, float ppd) {
    requireSameSize(reference, test);
    return ldrFlipLinear(clampedRgb(reference), clampedRgb(test), reference.width, reference.height,
                         ppd);
}

float hdrFlipToneMap(float x) {
    double v = std::max(static_cast<double>(x), 0.0);
    if (!std::isfinite(v)) return 1.0f;  // inf / inf: a very bright pixel saturates
    double t =
        (kTone[0] * v * v + kTone[1] * v + kTone[2]) / (kTone[3] * v * v + kTone[4] * v + kTone[5]);
    return static_cast<float>(std::clamp(t, 0.0, 1.0));
}

ExposureRange hdrFlipExposureRange(const Image& reference, const std::vector<uint8_t>& mask) {
    // t_max = t_min = 0.85 (EG 2021 sec. 4.2): the brightest pixel is shown just below white at
    // the start exposure, the median pixel at the stop exposure.
    const double toneTarget = 0.85;
    double xMax = toneInverse(toneTarget), xMin = toneInverse(toneTarget);
    std::vector<float> luminances;
    luminances.reserve(reference.pixels.size());
    for (size_t i = 0; i < reference.pixels.size(); ++i) {
        if (!mask.empty() && !mask[i]) continue;
        glm::vec3 rgb(reference.pixels[i]);
        for (int c = 0; c < 3; ++c) rgb[c] = std::max(finiteOrZero(rgb[c]), 0.0f);
        luminances.push_back(shading::luminance(rgb));
    }
    ExposureRange range;
    if (luminances.empty()) return range;
    auto middle = luminances.begin() + static_cast<std::ptrdiff_t>(luminances.size() / 2);
    std::nth_element(luminances.begin(), middle, luminances.end());
    double yMedian = *middle;
    double yMax = *std::max_element(luminances.begin(), luminances.end());
    if (yMax <= 0.0) return range;  // an all-black reference: one exposure at 0 EV
    if (yMedian <= 0.0) {
        // More than half the pixels are black, which the paper's log2(x_min / Y_median) cannot
        // take: use the median of the lit pixels instead.
        std::vector<float> lit;
        for (float y : luminances)
            if (y > 0.0f) lit.push_back(y);
        auto litMiddle = lit.begin() + static_cast<std::ptrdiff_t>(lit.size() / 2);
        std::nth_element(lit.begin(), litMiddle, lit.end());
        yMedian = *litMiddle;
    }
    range.start = static_cast<float>(std::log2(xMax / yMax));
    range.stop = static_cast<float>(std::log2(xMin / yMedian));
    range.count = range.start == range.stop
                      ? 1
                      : std::max(2, static_cast<int>(std::ceil(range.stop - range.start)));
    return range;
}

std::vector<float> hdrFlip(const Image& reference, const Image& test, float ppd,
                           const ExposureRange& range) {
    requireSameSize(reference, test);
    std::vector<float> result(reference.pixels.size(), 0.0f);
    int count = std::max(range.count, 1);
    float step = count > 1 ? (range.stop - range.start) / static_cast<float>(count - 1) : 0.0f;
    std::vector<glm::vec3> ref(reference.pixels.size()), tst(test.pixels.size());
    for (int e = 0; e < count; ++e) {
        float scale = std::exp2(range.start + static_cast<float>(e) * step);
        for (size_t i = 0; i < ref.size(); ++i) {
            for (int c = 0; c < 3; ++c) {
                ref[i][c] = hdrFlipToneMap(scale * finiteOrZero(reference.pixels[i][c]));
                tst[i][c] = hdrFlipToneMap(scale * finiteOrZero(test.pixels[i][c]));
            }
        }
        std::vector<float> ldr = ldrFlipLinear(ref, tst, reference.width, reference.height, ppd);
        for (size_t i = 0; i < result.size(); ++i) result[i] = std::max(result[i], ldr[i]);
    }
    return result;
}

}  // namespace pbr::diff
