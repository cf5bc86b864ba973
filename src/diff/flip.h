// flip.h — the FLIP perceptual error map between a reference and a test image.
//   LDR-FLIP: Andersson, Nilsson, Akenine-Moller, Oskarsson, Astrom, Fairchild 2020, "FLIP: A
//             Difference Evaluator for Alternating Images", HPG 2020.
//   HDR-FLIP: Andersson, Nilsson, Shirley, Akenine-Moller 2021, "Visualizing Errors in Rendered
//             High Dynamic Range Images", Eurographics 2021; and Ray Tracing Gems II ch. 19.
// Every pixel's error lies in [0, 1]; identical images give exactly 0 everywhere.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace pbr::diff {

// Pixels per degree of visual angle for an observer `distanceM` metres from a monitor `widthM`
// metres wide showing `resolutionX` pixels across.
float pixelsPerDegree(float distanceM, float widthM, float resolutionX);

// FLIP's default observer: 0.7 m from a 0.7 m wide 3840-pixel monitor, about 67.02 ppd.
float defaultPixelsPerDegree();

// LDR-FLIP of two linear images (rgb used, alpha ignored) of the same size. Values are clamped to
// [0, 1] first: that is the sRGB-decoded display image FLIP's colour pipeline starts from, so a
// PNG read through pbr::loadImage goes in as it is. Returns width * height errors, row-major.
std::vector<float> ldrFlip(const Image& reference, const Image& test, float pixelsPerDegree);

// HDR-FLIP's exposure bracket (RTG II ch. 19 / EG 2021 sec. 4): start = log2(x_max / Y_max),
// stop = log2(x_min / Y_median), where x_max and x_min are the inputs for which the tone mapper
// reaches 0.85 and Y are the reference's luminances over `mask` (all pixels when empty);
// count = max(2, ceil(stop - start)), or 1 when start == stop.
struct ExposureRange {
    float start = 0.0f;
    float stop = 0.0f;
    int count = 1;
};
ExposureRange hdrFlipExposureRange(const Image& reference, const std::vector<uint8_t>& mask);

// HDR-FLIP: per pixel, the maximum of LDR-FLIP over `range.count` exposures evenly spaced from
// start to stop, each image exposed by 2^e and tone mapped with FLIP's ACES curve.
std::vector<float> hdrFlip(const Image& reference, const Image& test, float pixelsPerDegree,
                           const ExposureRange& range);

// The tone curve HDR-FLIP assumes: Narkowicz's ACES fit with the 0.6 pre-exposure folded into
// its coefficients, clamped to [0, 1]. Part of the metric's definition, not a display mapping.
float hdrFlipToneMap(float x);

}  // namespace pbr::diff
