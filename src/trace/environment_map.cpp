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
    pdfUv_.assign(n, 0.0f);
    std::vector<float> aliasProbability(n, 1.0f);
    std::vector<uint32_t> alias(n);
    for (size_t i = 0; i < n; ++i) alias[i] = uint32_t(i);
    if (!(total > 0.0)) {
        // A black map: sample() reports pdf 0, pdf() returns 0.
        packAliasTable(aliasProbability, alias);
        return;
    }
    // The texel's probability is w / total; per unit uv area it is that times W H.
    for (size_t i = 0; i < n; ++i) pdfUv_[i] = float(weight[i] / total * double(n));
    // Vose's alias table: scaled probabilities n p_i, split into small (< 1) and large.
    std::vector<double> scaled(n);
    std::vector<uint32_t> small, large;
    for (size_t i = 0; i < n; ++i) {
        scaled[i] = weight[i] / total * double(n);
        (scaled[i] < 1.0 ? small : large).push_back(uint32_t(i));
    }
    while (!small.empty() && !large.empty()) {
        uint32_t s = small.back();
        small.pop_back();
        uint32_t l = large.back();
        aliasProbability[s] = float(scaled[s]);
        alias[s] = l;
        scaled[l] = (scaled[l] + scaled[s]) - 1.0;
        if (scaled[l] < 1.0) {
            large.pop_back();
            small.push_back(l);
        }
    }
    // Left-overs are 1 up to rounding.
    for (uint32_t i : large) aliasProbability[i] = 1.0f;
    for (uint32_t i : small) aliasProbability[i] = 1.0f;
    packAliasTable(aliasProbability, alias);
}

void EnvironmentMap::packAliasTable(const std::vector<float>& probability,
                                    const std::vector<uint32_t>& alias) {
    auto texel = [this](uint32_t i) {
        return (i % uint32_t(width_)) | ((i / uint32_t(width_)) << 16);
    };
    aliasTable_.resize(probability.size());
    for (size_t i = 0; i < probability.size(); ++i) {
        AliasEntry& e = aliasTable_[i];
        e.probability = probability[i];
        e.pdfUv[0] = pdfUv_[i];
        e.pdfUv[1] = pdfUv_[alias[i]];
        e.texel[0] = texel(uint32_t(i));
        e.texel[1] = texel(alias[i]);
    }
}

}  // namespace pbr::trace
