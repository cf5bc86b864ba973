// flip_filter.h — the spatial filters of FLIP (Andersson et al. 2020, sec. 3.1 and 3.2), all
// separable: the contrast sensitivity functions of the colour pipeline (sums of Gaussians) and the
// edge/point detectors of the feature pipeline (first/second Gaussian derivatives). Borders
// replicate the edge pixel, as the reference implementation does.
#pragma once

#include <cstddef>
#include <vector>

namespace pbr::diff {

// One float per pixel, row-major from the top row.
struct Plane {
    int width = 0;
    int height = 0;
    std::vector<float> values;

    Plane() = default;
    Plane(int w, int h) : width(w), height(h), values(static_cast<std::size_t>(w) * h, 0.0f) {}
    float& at(int x, int y) { return values[static_cast<std::size_t>(y) * width + x]; }
    float at(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

// kernel(x, y) = horizontal[x + r] * vertical[y + r], both of odd length 2r + 1.
struct SeparableKernel {
    std::vector<float> horizontal;
    std::vector<float> vertical;
};

// Correlation of `in` with the sum of the separable terms (clamp-to-edge borders).
Plane filterPlane(const Plane& in, const std::vector<SeparableKernel>& terms);

enum class CsfChannel { Achromatic, RedGreen, BlueYellow };

// Spatial CSF of one YCxCz channel at `pixelsPerDegree` (FLIP eq. 2: a1 sqrt(pi/b1)
// exp(-pi^2 d^2/b1) + a2 sqrt(pi/b2) exp(-pi^2 d^2/b2), d in degrees), normalised to sum 1 over
// the (2r+1)^2 support, r = ceil(3 sqrt(b_max / (2 pi^2)) ppd) with b_max over all channels.
std::vector<SeparableKernel> csfKernel(CsfChannel channel, float pixelsPerDegree);

// Edge (first derivative of a Gaussian along x) and point (second derivative along x) detectors,
// sd = 0.5 w ppd with w = 0.082 degrees (FLIP sec. 3.2), radius ceil(3 sd); positive weights sum
// to 1 and negative weights to -1. The y-direction detector swaps horizontal and vertical.
SeparableKernel edgeKernelX(float pixelsPerDegree);
SeparableKernel pointKernelX(float pixelsPerDegree);
SeparableKernel transposed(const SeparableKernel& kernel);

}  // namespace pbr::diff
