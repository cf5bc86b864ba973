#include "trace/environment_map.h"

#include <cmath>

#include "core/error.h"
#include "core/shading.h"

namespace pbr::trace {

namespace {

// Weights of texels c-1, c, c+1 in the mean of the 1D linear interpolant over [c-1/2, c+1/2]:
// the integral of the hat functions over the texel, 1/8, 3/4, 1/8.
constexpr float kSideWeight = 0.125f;
constexpr float kCentreWeight = 0.75f;
constexpr double kPi = 3.14159265358979323846;

// The CDF of n weights >= 0 (uniform where they sum to 0) as n + 1 nondecreasing values from
// exactly 0 to exactly 1 (the prefix sums over their own total, in one summation order, so none
// exceeds 1), and its guide: guide[k] is the interval that holds (k - 1) / n, one slot below
// k / n, so that u * n rounded up across a slot boundary still starts at or below u's interval
// (invertGuidedCdf only searches forward).
void buildGuidedCdf(const double* weights, int n, double* cdf, uint32_t* guide) {
    cdf[0] = 0.0;
    for (int i = 0; i < n; ++i) cdf[i + 1] = cdf[i] + weights[i];
    const double total = cdf[n];
    for (int i = 1; i < n; ++i) cdf[i] = total > 0.0 ? cdf[i] / total : double(i) / double(n);
    cdf[n] = 1.0;
    int i = 0;
    for (int k = 0; k < n; ++k) {
        const double u = double(std::max(k - 1, 0)) / double(n);
        while (i + 1 < n && cdf[i + 1] <= u) ++i;
        guide[k] = uint32_t(i);
    }
}

}  // namespace

EnvironmentMap::EnvironmentMap(const Image& equirect)
    : width_(equirect.width), height_(equirect.height) {
    if (width_ < 1 || height_ < 1 || equirect.pixels.size() != size_t(width_) * size_t(height_))
        throw Error("environment: the image is empty");
    if (width_ > 0xFFFF || height_ > 0xFFFF)
        throw Error("environment: the image is larger than 65535 texels on a side");
    const size_t n = size_t(width_) * size_t(height_);
    std::vector<glm::vec3> clean(n);
    for (size_t i = 0; i < n; ++i) {
        glm::vec3 c(equirect.pixels[i]);
        for (int k = 0; k < 3; ++k) c[k] = std::isfinite(c[k]) && c[k] > 0.0f ? c[k] : 0.0f;
        clean[i] = c;
    }
    // The padded copy lookupUv reads: column W repeats column 0 (the wrap in u) and row H
    // repeats row H - 1 (the clamp in v), so texel (x0 + 1, y0 + 1) needs no wrap or clamp.
    const size_t stride = size_t(width_) + 1;
    texels_.resize(stride * (size_t(height_) + 1));
    for (int y = 0; y <= height_; ++y) {
        const glm::vec3* row = &clean[size_t(glm::min(y, height_ - 1)) * size_t(width_)];
        glm::vec3* padded = &texels_[size_t(y) * stride];
        for (int x = 0; x < width_; ++x) padded[x] = row[x];
        padded[width_] = row[0];
    }
    // The tables of sampleDirection's angles (environment_map.h); in double, rounded once.
    angleTables_ = width_ >= 16 && height_ >= 8;
    if (angleTables_) {
        rowAngles_.resize(size_t(height_));
        for (int y = 0; y < height_; ++y) {
            double theta = (double(y) + 0.5) / double(height_) * kPi;
            rowAngles_[size_t(y)] = glm::vec2(float(std::sin(theta)), float(std::cos(theta)));
        }
        columnAngles_.resize(size_t(width_));
        for (int x = 0; x < width_; ++x) {
            double phi = ((double(x) + 0.5) / double(width_) - 0.5) * 2.0 * kPi;
            columnAngles_[size_t(x)] = glm::vec2(float(std::sin(phi)), float(std::cos(phi)));
        }
    }
    std::vector<float> lum(n);
    for (size_t i = 0; i < n; ++i) lum[i] = shading::luminance(clean[i]);
    // Separable (1/8, 3/4, 1/8) filter: along u with wraparound, then along v with clamping,
    // exactly the addressing of lookupUv.
    std::vector<float> rowFiltered(n);
    for (int y = 0; y < height_; ++y) {
        const float* row = &lum[size_t(y) * size_t(width_)];
        for (int x = 0; x < width_; ++x) {
            int xl = x == 0 ? width_ - 1 : x - 1;
            int xr = x == width_ - 1 ? 0 : x + 1;
            rowFiltered[size_t(y) * size_t(width_) + size_t(x)] =
                kSideWeight * (row[xl] + row[xr]) + kCentreWeight * row[x];
        }
    }
    std::vector<double> weight(n);
    double total = 0.0;
    for (int y = 0; y < height_; ++y) {
        int yu = y == 0 ? 0 : y - 1;
        int yd = y == height_ - 1 ? y : y + 1;
        float sinTheta = std::sin((float(y) + 0.5f) / float(height_) * shading::PI);
        for (int x = 0; x < width_; ++x) {
            auto at = [&](int yy) { return rowFiltered[size_t(yy) * size_t(width_) + size_t(x)]; };
            double w =
                double(kSideWeight * (at(yu) + at(yd)) + kCentreWeight * at(y)) * double(sinTheta);
            weight[size_t(y) * size_t(width_) + size_t(x)] = w;
            total += w;
        }
    }
    // The CDFs of the inversion (header): each row's conditional CDF over its columns, then the
    // marginal over the rows' totals, all in double. A row (or the whole map) of weight 0 gets a
    // uniform CDF that keeps the search in bounds; the density scale stays 0 for a black map.
    const size_t cdfStride = size_t(width_) + 1;
    columnCdf_.assign(cdfStride * size_t(height_), 0.0);
    columnGuide_.assign(n, 0u);
    std::vector<double> rowWeight(size_t(height_), 0.0);
    for (int y = 0; y < height_; ++y) {
        const double* w = &weight[size_t(y) * size_t(width_)];
        for (int x = 0; x < width_; ++x) rowWeight[size_t(y)] += w[x];
        buildGuidedCdf(w, width_, &columnCdf_[size_t(y) * cdfStride],
                       &columnGuide_[size_t(y) * size_t(width_)]);
    }
    rowCdf_.assign(size_t(height_) + 1, 0.0);
    rowGuide_.assign(size_t(height_), 0u);
    buildGuidedCdf(rowWeight.data(), height_, rowCdf_.data(), rowGuide_.data());
    pdfUv_.assign(n, 0.0f);
    if (!(total > 0.0)) return;  // a black map: sample() reports pdf 0, pdf() returns 0
    uvDensityScale_ = double(n);
    // pdf() gives each texel the probability the inversion draws it with (its two intervals).
    for (int y = 0; y < height_; ++y) {
        const double rowWidth = rowCdf_[size_t(y) + 1] - rowCdf_[size_t(y)];
        const double* cdf = &columnCdf_[size_t(y) * cdfStride];
        for (int x = 0; x < width_; ++x)
            pdfUv_[size_t(y) * size_t(width_) + size_t(x)] =
                float(rowWidth * (cdf[x + 1] - cdf[x]) * uvDensityScale_);
    }
}

}  // namespace pbr::trace
