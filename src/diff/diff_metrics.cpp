// diff_metrics.cpp — RMSE, PSNR, relMAE, max error, FLIP pooling and the verdict (definitions in
// diff_metrics.h).
#include "diff/diff_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/shading.h"

namespace pbr::diff {

namespace {

// pbrview's coverage alpha is 1 on the model and 0 off it; an anti-aliased edge pixel counts when
// the model covers at least half of it.
const float kCoveredAlpha = 0.5f;

bool finiteRgb(const glm::vec4& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Non-finite channels enter the sums as 0 so that the report stays readable; such pixels are
// counted and fail the comparison on their own (verdict()).
glm::vec3 sanitized(const glm::vec4& p) {
    glm::vec3 rgb(p);
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(rgb[c])) rgb[c] = 0.0f;
    return rgb;
}

const double kInfinity = std::numeric_limits<double>::infinity();

// Does the aggregate metric exceed the threshold? PSNR is better when larger, so for it
// "exceeding" means falling below. An unset threshold means "any difference".
bool aggregateExceeds(const DiffReport& r, Metric m, std::optional<double> threshold) {
    switch (m) {
        case Metric::Psnr:
            return r.psnr < threshold.value_or(kInfinity);
        case Metric::Rmse:
            return r.rmse > threshold.value_or(0.0);
        case Metric::RelMae:
            return r.relMae > threshold.value_or(0.0);
        default:
            return r.flipMean > threshold.value_or(0.0);
    }
}

}  // namespace

Metric decidingMetric(Metric metric) {
    return metric == Metric::All ? Metric::Flip : metric;
}

const char* metricName(Metric metric) {
    switch (metric) {
        case Metric::Flip:
            return "flip";
        case Metric::Psnr:
            return "psnr";
        case Metric::Rmse:
            return "rmse";
        case Metric::RelMae:
            return "relmae";
        default:
            return "all";
    }
}

double percentOver(const DiffReport& report, double threshold) {
    if (report.pixelError.empty() || report.coveredPixels == 0)
        return std::numeric_limits<double>::quiet_NaN();
    size_t over = 0;
    for (size_t i = 0; i < report.pixelError.size(); ++i)
        if (report.covered[i] && static_cast<double>(report.pixelError[i]) > threshold) ++over;
    return 100.0 * static_cast<double>(over) / static_cast<double>(report.coveredPixels);
}

DiffReport compareImages(const Image& test, const Image& reference, const DiffSettings& settings) {
    if (test.width != reference.width || test.height != reference.height)
        throw Error("the images differ in size: test is " + std::to_string(test.width) + "x" +
                        std::to_string(test.height) + ", reference is " +
                        std::to_string(reference.width) + "x" + std::to_string(reference.height),
                    kExitSizeMismatch);
    Metric deciding = decidingMetric(settings.metric);
    if (settings.failPercent && deciding == Metric::Psnr)
        throw Error(
            "--fail-percent needs a per-pixel error; PSNR has none (use flip, rmse or relmae)");

    DiffReport r;
    r.width = reference.width;
    r.height = reference.height;
    const size_t n = reference.pixels.size();
    r.covered.assign(n, 1);
    if (settings.mask == MaskMode::Alpha)
        for (size_t i = 0; i < n; ++i) r.covered[i] = reference.pixels[i].w >= kCoveredAlpha;
    r.coveredPixels = static_cast<size_t>(std::count(r.covered.begin(), r.covered.end(), 1));
    if (r.coveredPixels == 0)
        throw Error(
            "the reference's alpha covers no pixel (alpha >= 0.5 nowhere); "
            "use --mask none to compare every pixel");

    double squared = 0.0, displaySquared = 0.0, absolute = 0.0, referenceAbsolute = 0.0;
    for (size_t i = 0; i < n; ++i) {
        if (!r.covered[i]) continue;
        if (!finiteRgb(test.pixels[i]) || !finiteRgb(reference.pixels[i])) ++r.nonfinitePixels;
        glm::vec3 t = sanitized(test.pixels[i]), ref = sanitized(reference.pixels[i]);
        glm::vec3 td = shading::displayEncode(t, settings.exposureEv, settings.tonemap);
        glm::vec3 rd = shading::displayEncode(ref, settings.exposureEv, settings.tonemap);
        for (int c = 0; c < 3; ++c) {
            double d = static_cast<double>(t[c]) - static_cast<double>(ref[c]);
            double dd = static_cast<double>(td[c]) - static_cast<double>(rd[c]);
            squared += d * d;
            displaySquared += dd * dd;
            absolute += std::abs(d);
            referenceAbsolute += std::abs(static_cast<double>(ref[c]));
            if (std::abs(d) > r.maxError) {
                r.maxError = std::abs(d);
                r.maxErrorX = static_cast<int>(i % static_cast<size_t>(r.width));
                r.maxErrorY = static_cast<int>(i / static_cast<size_t>(r.width));
            }
        }
    }
    double samples = 3.0 * static_cast<double>(r.coveredPixels);
    r.rmse = std::sqrt(squared / samples);
    double displayMse = displaySquared / samples;
    r.psnr = displayMse > 0.0 ? 10.0 * std::log10(1.0 / displayMse) : kInfinity;
    r.relMae = referenceAbsolute > 0.0 ? absolute / referenceAbsolute
               : absolute > 0.0        ? kInfinity
                                       : 0.0;

    r.hdrFlip = settings.hdrFlip;
    if (settings.hdrFlip) {
        r.exposures = hdrFlipExposureRange(reference, r.covered);
        r.flipMap = hdrFlip(reference, test, settings.pixelsPerDegree, r.exposures);
    } else {
        r.flipMap = ldrFlip(reference, test, settings.pixelsPerDegree);
    }
    double flipSum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        if (!r.covered[i]) continue;
        flipSum += static_cast<double>(r.flipMap[i]);
        r.flipMax = std::max(r.flipMax, static_cast<double>(r.flipMap[i]));
    }
    r.flipMean = flipSum / static_cast<double>(r.coveredPixels);

    if (deciding != Metric::Psnr) {
        r.pixelError.assign(n, 0.0f);
        double meanReference = referenceAbsolute / static_cast<double>(r.coveredPixels);
        for (size_t i = 0; i < n; ++i) {
            if (!r.covered[i]) continue;
            glm::vec3 d = glm::abs(sanitized(test.pixels[i]) - sanitized(reference.pixels[i]));
            if (deciding == Metric::Flip) {
                r.pixelError[i] = r.flipMap[i];
            } else if (deciding == Metric::Rmse) {
                r.pixelError[i] = std::max(d.x, std::max(d.y, d.z));
            } else {
                double sum =
                    static_cast<double>(d.x) + static_cast<double>(d.y) + static_cast<double>(d.z);
                r.pixelError[i] = static_cast<float>(meanReference > 0.0 ? sum / meanReference
                                                     : sum > 0.0         ? kInfinity
                                                                         : 0.0);
            }
        }
    }
    r.percentOverFail = percentOver(r, settings.fail.value_or(0.0));
    r.status = verdict(r, settings);
    return r;
}

int verdict(const DiffReport& report, const DiffSettings& settings) {
    if (report.nonfinitePixels > 0) return kExitFail;
    Metric m = decidingMetric(settings.metric);
    auto beyond = [&](std::optional<double> threshold) {
        if (settings.failPercent)
            return percentOver(report, threshold.value_or(0.0)) > *settings.failPercent;
        return aggregateExceeds(report, m, threshold);
    };
    if (beyond(settings.fail)) return kExitFail;
    if (settings.warn && beyond(settings.warn)) return kExitWarn;
    return kExitPass;
}

}  // namespace pbr::diff
