// diff_metrics.h — every number `pbrview diff` reports about a test image against a reference,
// and the pass/warn/fail verdict. Definitions (N = covered pixels, c over r, g, b; t = test,
// r = reference, both linear radiance):
//   RMSE   = sqrt( sum (t - r)^2 / (3 N) )
//   PSNR   = 10 log10( 1 / MSE' ) dB, MSE' the mean squared error of the display images
//            displayEncode(x, exposure, tonemap) (shaders/shared/tonemap.glsl, values in [0, 1]);
//            +infinity when they are identical
//   relMAE = sum |t - r| / sum |r|   (relative mean absolute error; 0 when both sums are 0,
//            +infinity when only the reference is black)
//   max error = max over covered pixels and channels of |t - r|, with its pixel
//   FLIP   = mean of the LDR-FLIP or HDR-FLIP map (flip.h) over the covered pixels; the map
//            itself is computed on the whole image, since its filters need the neighbourhood.
// A pixel is covered when the reference's alpha is >= 0.5 (MaskMode::Alpha) or always
// (MaskMode::None).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "diff/flip.h"
#include "image/image.h"

namespace pbr::diff {

enum class Metric { Flip, Psnr, Rmse, RelMae, All };
enum class MaskMode { Alpha, None };

// Exit status in the manner of OpenImageIO's idiff.
enum ExitStatus : int {
    kExitPass = 0,
    kExitWarn = 1,
    kExitFail = 2,
    kExitSizeMismatch = 3,
    kExitUnreadable = 4,
};

struct DiffSettings {
    Metric metric = Metric::All;
    MaskMode mask = MaskMode::Alpha;
    bool hdrFlip = false;  // HDR-FLIP instead of LDR-FLIP (the CLI sets it for EXR/HDR input)
    float pixelsPerDegree = defaultPixelsPerDegree();
    float exposureEv = 0.0f;  // PSNR's display encoding
    int tonemap = 0;          // shading::TONEMAP_*, PSNR's display encoding
    // Thresholds, in the unit of the metric that decides (decidingMetric()). Without --fail,
    // any difference at all fails (idiff's default): error > 0, or PSNR < infinity.
    std::optional<double> fail;
    std::optional<double> warn;
    // With a percent P: the verdict compares P with the percentage of covered pixels whose pixel
    // error exceeds the threshold (idiff: "fail if more than P% of the pixels exceed T").
    std::optional<double> failPercent;
};

// The metric the thresholds apply to: the one chosen, or FLIP for Metric::All.
Metric decidingMetric(Metric metric);
const char* metricName(Metric metric);

struct DiffReport {
    int width = 0;
    int height = 0;
    size_t coveredPixels = 0;
    size_t nonfinitePixels = 0;  // covered test pixels with a NaN or infinite channel
    double rmse = 0.0;
    double psnr = 0.0;  // dB, +infinity for identical display images
    double relMae = 0.0;
    double maxError = 0.0;
    int maxErrorX = 0, maxErrorY = 0;
    double flipMean = 0.0;
    double flipMax = 0.0;
    bool hdrFlip = false;
    ExposureRange exposures;        // HDR-FLIP only
    std::vector<float> flipMap;     // width * height, row-major; the heat map's input
    std::vector<uint8_t> covered;   // width * height, 1 where covered
    std::vector<float> pixelError;  // width * height, the per-pixel error below (0 where not
                                    // covered; empty for PSNR)
    double percentOverFail = 0.0;   // % of covered pixels whose pixel error exceeds the fail
                                    // threshold (0 when unset); NaN for PSNR (no pixel error)
    int status = kExitPass;         // kExitPass, kExitWarn or kExitFail
};

// The per-pixel error --fail-percent counts, for pixel i (covered) under `metric`:
//   FLIP / All: the FLIP map value;  RMSE: max over channels |t - r|;
//   relMAE: sum_c |t - r| / (sum |r| / N), whose mean over the covered pixels is relMAE itself.
// Not defined for PSNR.

// Percentage of covered pixels whose pixel error is > threshold (NaN for PSNR).
double percentOver(const DiffReport& report, double threshold);

// Computes every metric and the verdict. Throws pbr::Error (exit kExitSizeMismatch) when the
// sizes differ, and pbr::Error (bad input) when the mask leaves no covered pixel or a percent is
// given with PSNR.
DiffReport compareImages(const Image& test, const Image& reference, const DiffSettings& settings);

// pass / warn / fail from the report's metrics and the settings' thresholds (see DiffSettings).
int verdict(const DiffReport& report, const DiffSettings& settings);

}  // namespace pbr::diff
