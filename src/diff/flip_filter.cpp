// flip_filter.cpp — separable filtering and the FLIP kernels (see flip_filter.h).
#include "diff/flip_filter.h"

#include <algorithm>
#include <cmath>

#include "core/shading.h"

namespace pbr::diff {

namespace {

// One 1D correlation pass along x (alongX) or y, clamp-to-edge.
Plane pass(const Plane& in, const std::vector<float>& taps, bool alongX) {
    Plane out(in.width, in.height);
    int radius = static_cast<int>(taps.size() / 2);
    for (int y = 0; y < in.height; ++y) {
        for (int x = 0; x < in.width; ++x) {
            float sum = 0.0f;
            for (int k = -radius; k <= radius; ++k) {
                int sx = alongX ? std::clamp(x + k, 0, in.width - 1) : x;
                int sy = alongX ? y : std::clamp(y + k, 0, in.height - 1);
                sum += taps[static_cast<size_t>(k + radius)] * in.at(sx, sy);
            }
            out.at(x, y) = sum;
        }
    }
    return out;
}

// Gaussian-derivative detector of FLIP sec. 3.2; `second` picks the point (2nd derivative) one.
SeparableKernel derivativeKernelX(float pixelsPerDegree, bool second) {
    // w = 0.082 degrees: peak-to-trough width (2 standard deviations) of the human edge detector.
    const float w = 0.082f;
    float sd = 0.5f * w * pixelsPerDegree;
    int radius = static_cast<int>(std::ceil(3.0f * sd));
    SeparableKernel k;
    k.horizontal.resize(static_cast<size_t>(2 * radius + 1));
    k.vertical.resize(k.horizontal.size());
    float positive = 0.0f, negative = 0.0f, gaussianSum = 0.0f;
    for (int i = -radius; i <= radius; ++i) {
        float x = static_cast<float>(i);
        float g = std::exp(-(x * x) / (2.0f * sd * sd));
        float h = second ? (x * x / (sd * sd) - 1.0f) * g : -x * g;
        k.horizontal[static_cast<size_t>(i + radius)] = h;
        k.vertical[static_cast<size_t>(i + radius)] = g;
        (h > 0.0f ? positive : negative) += h;
        gaussianSum += g;
    }
    // The 2D positive (negative) sum factors into the 1D positive (negative) sum of h times the sum
    // of g, so normalising each factor makes the 2D weights sum to +1 and -1.
    for (float& h : k.horizontal) h = h > 0.0f ? h / positive : h / -negative;
    for (float& g : k.vertical) g /= gaussianSum;
    return k;
}

}  // namespace

Plane filterPlane(const Plane& in, const std::vector<SeparableKernel>& terms) {
    Plane out(in.width, in.height);
    for (const SeparableKernel& term : terms) {
        Plane filtered = pass(pass(in, term.horizontal, true), term.vertical, false);
        for (size_t i = 0; i < out.values.size(); ++i) out.values[i] += filtered.values[i];
    }
    return out;
}

std::vector<SeparableKernel> csfKernel(CsfChannel channel, float pixelsPerDegree) {
    // FLIP sec. 3.1, Table 1 (fits of Mullen/Johnson-Fairchild CSFs); a2 = 0 removes the second
    // Gaussian of the achromatic and red-green channels, whose b2 = 1e-5 only guards a division.
    struct Gaussians {
        float a1, b1, a2, b2;
    };
    const Gaussians achromatic{1.0f, 0.0047f, 0.0f, 1e-5f};
    const Gaussians redGreen{1.0f, 0.0053f, 0.0f, 1e-5f};
    const Gaussians blueYellow{34.1f, 0.04f, 13.5f, 0.025f};
    const Gaussians& p = channel == CsfChannel::Achromatic ? achromatic
                         : channel == CsfChannel::RedGreen ? redGreen
                                                           : blueYellow;
    // One support for all channels, set by the widest Gaussian (b = 0.04): 3 standard deviations.
    const float maxB = 0.04f;
    const float pi = shading::PI;
    int radius =
        static_cast<int>(std::ceil(3.0f * std::sqrt(maxB / (2.0f * pi * pi)) * pixelsPerDegree));
    std::vector<SeparableKernel> terms;
    float total = 0.0f;
    for (int term = 0; term < 2; ++term) {
        float a = term == 0 ? p.a1 : p.a2;
        float b = term == 0 ? p.b1 : p.b2;
        if (a == 0.0f) continue;
        SeparableKernel k;
        float sum = 0.0f;
        for (int i = -radius; i <= radius; ++i) {
            float d = static_cast<float>(i) / pixelsPerDegree;  // degrees of visual angle
            float g = std::exp(-pi * pi * d * d / b);
            k.vertical.push_back(g);
            sum += g;
        }
        // exp(-pi^2 (dx^2 + dy^2) / b) = g(dx) g(dy); the weight a sqrt(pi / b) rides on one
        // factor.
        float weight = a * std::sqrt(pi / b);
        k.horizontal = k.vertical;
        for (float& g : k.horizontal) g *= weight;
        total += weight * sum * sum;
        terms.push_back(std::move(k));
    }
    for (SeparableKernel& k : terms)
        for (float& g : k.horizontal) g /= total;
    return terms;
}

SeparableKernel edgeKernelX(float pixelsPerDegree) {
    return derivativeKernelX(pixelsPerDegree, false);
}

SeparableKernel pointKernelX(float pixelsPerDegree) {
    return derivativeKernelX(pixelsPerDegree, true);
}

SeparableKernel transposed(const SeparableKernel& kernel) {
    return SeparableKernel{kernel.vertical, kernel.horizontal};
}

}  // namespace pbr::diff
