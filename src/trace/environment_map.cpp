#include "trace/environment_map.h"

#include <cmath>

#include "core/error.h"
#include "core/shading.h"

namespace pbr::trace {

namespace {

// Cells per texel side of the sampling density: the bilinear radiance varies across a texel,
// most on the edges of small bright lights, where a density constant over the texel makes
// L / pdf swing between ~0 and ~2x. Noise at 16/64/256 spp on the canonical sphere (relMAE of
// two seeds / sqrt 2), matte_white studio: 1 cell 0.0781/0.0306/0.0142, 2: 0.0588/0.0208/0.0093,
// 4: 0.0541/0.0188/0.0068, 8: 0.0519/0.0160/0.0058 (Cycles 3.4: 0.0496/0.0170/0.0064). 4 up
// to 512-texel-wide maps, fewer on wider ones (a wider map's lights span more texels, so less of
// them is edge), a power of two (the cell's texel is a shift away). As a log2.
constexpr int kMaxCellColumns = 2048;
int cellsPerTexelShift(int width) {
    const int k = std::clamp(kMaxCellColumns / width, 1, 4);
    return k >= 4 ? 2 : k >= 2 ? 1 : 0;
}
// A cell's quantized weight: 255 for the texel's brightest, >= 1 for any weight > 0.
constexpr double kCellWeightLevels = 255.0;
constexpr double kPi = 3.14159265358979323846;

// The CDF of n weights >= 0 (uniform where they sum to 0) as n + 1 nondecreasing values from
// exactly 0 to exactly 1 (the prefix sums over their own total, in one summation order, so none
// exceeds 1), and its guide: guide[k] is the interval that holds (k - 1) / n, one slot below
// k / n, so that u * n rounded up across a slot boundary still starts at or below u's interval
// (invertGuidedCdf only searches forward).
void buildGuidedCdf(const double* weights, int n, double* cdf, uint16_t* guide) {
    cdf[0] = 0.0;
    for (int i = 0; i < n; ++i) cdf[i + 1] = cdf[i] + weights[i];
    const double total = cdf[n];
    for (int i = 1; i < n; ++i) cdf[i] = total > 0.0 ? cdf[i] / total : double(i) / double(n);
    cdf[n] = 1.0;
    int i = 0;
    for (int k = 0; k < n; ++k) {
        const double u = double(std::max(k - 1, 0)) / double(n);
        while (i + 1 < n && cdf[i + 1] <= u) ++i;
        guide[k] = uint16_t(i);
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
    cellShift_ = cellsPerTexelShift(width_);
    const int k = 1 << cellShift_;
    cellsX_ = width_ * k;
    cellsY_ = height_ * k;
    // The tables of sampleDirection's angles (environment_map.h); in double, rounded once.
    angleTables_ = cellsX_ >= 16 && cellsY_ >= 8;
    if (angleTables_) {
        rowAngles_.resize(size_t(cellsY_));
        for (int y = 0; y < cellsY_; ++y) {
            double theta = (double(y) + 0.5) / double(cellsY_) * kPi;
            rowAngles_[size_t(y)] = glm::vec2(float(std::sin(theta)), float(std::cos(theta)));
        }
        columnAngles_.resize(size_t(cellsX_));
        for (int x = 0; x < cellsX_; ++x) {
            double phi = ((double(x) + 0.5) / double(cellsX_) - 0.5) * 2.0 * kPi;
            columnAngles_[size_t(x)] = glm::vec2(float(std::sin(phi)), float(std::cos(phi)));
        }
    }
    std::vector<float> lum(n);
    for (size_t i = 0; i < n; ++i) lum[i] = shading::luminance(clean[i]);
    // The mean of the 1D linear interpolant over cell s of a texel, as weights of the texel's
    // left neighbour, itself and its right neighbour: over [a, b] in texel units about the centre,
    // the hats give the neighbours mean(max(-t, 0)) and mean(max(t, 0)) (1/8, 3/4, 1/8 for one
    // cell per texel; 1/4, 3/4, 0 and 0, 3/4, 1/4 for two).
    std::vector<glm::vec3> cellWeights(static_cast<size_t>(k));
    for (int c = 0; c < k; ++c) {
        double a = double(c) / k - 0.5, b = double(c + 1) / k - 0.5;
        auto sq = [](double t) { return t * t; };
        double left = (sq(std::max(-a, 0.0)) - sq(std::max(-b, 0.0))) * 0.5 / (b - a);
        double right = (sq(std::max(b, 0.0)) - sq(std::max(a, 0.0))) * 0.5 / (b - a);
        cellWeights[size_t(c)] = glm::vec3(float(left), float(1.0 - left - right), float(right));
    }
    // Separable: along u with wraparound, then along v with clamping, exactly the addressing of
    // lookupUv.
    const size_t cells = size_t(cellsX_) * size_t(cellsY_);
    std::vector<float> rowFiltered(size_t(height_) * size_t(cellsX_));
    for (int y = 0; y < height_; ++y) {
        const float* row = &lum[size_t(y) * size_t(width_)];
        for (int x = 0; x < width_; ++x) {
            int xl = x == 0 ? width_ - 1 : x - 1;
            int xr = x == width_ - 1 ? 0 : x + 1;
            for (int c = 0; c < k; ++c) {
                glm::vec3 w = cellWeights[size_t(c)];
                rowFiltered[size_t(y) * size_t(cellsX_) + size_t(x * k + c)] =
                    w.x * row[xl] + w.y * row[x] + w.z * row[xr];
            }
        }
    }
    std::vector<double> weight(cells);
    double total = 0.0;
    for (int y = 0; y < height_; ++y) {
        int yu = y == 0 ? 0 : y - 1;
        int yd = y == height_ - 1 ? y : y + 1;
        for (int c = 0; c < k; ++c) {
            const int cy = y * k + c;
            glm::vec3 w = cellWeights[size_t(c)];
            float sinTheta = std::sin((float(cy) + 0.5f) / float(cellsY_) * shading::PI);
            for (int x = 0; x < cellsX_; ++x) {
                auto at = [&](int yy) {
                    return rowFiltered[size_t(yy) * size_t(cellsX_) + size_t(x)];
                };
                double cellWeight =
                    double(w.x * at(yu) + w.y * at(y) + w.z * at(yd)) * double(sinTheta);
                weight[size_t(cy) * size_t(cellsX_) + size_t(x)] = cellWeight;
                total += cellWeight;
            }
        }
    }
    // Per texel: its cells' total (the first level's weight) and their weights quantized
    // against the brightest (the second level, header).
    const size_t texelCount = size_t(width_) * size_t(height_);
    std::vector<double> texelWeight(texelCount, 0.0);
    texelCells_.assign(texelCount, TexelCells{});
    for (int ty = 0; ty < height_; ++ty) {
        for (int tx = 0; tx < width_; ++tx) {
            auto cellWeight = [&](int i, int j) {
                return weight[size_t(ty * k + i) * size_t(cellsX_) + size_t(tx * k + j)];
            };
            double sum = 0.0, brightest = 0.0;
            for (int i = 0; i < k; ++i)
                for (int j = 0; j < k; ++j) {
                    sum += cellWeight(i, j);
                    brightest = std::max(brightest, cellWeight(i, j));
                }
            const size_t t = size_t(ty) * size_t(width_) + size_t(tx);
            texelWeight[t] = sum;
            TexelCells& record = texelCells_[t];
            // A texel of weight 0 is never drawn; uniform weights keep its record valid.
            auto quantized = [&](double w) {
                if (!(brightest > 0.0)) return 1;
                if (!(w > 0.0)) return 0;
                return std::max(1, int(std::lround(kCellWeightLevels * w / brightest)));
            };
            int rowEnd = 0;
            for (int i = 0; i < k; ++i) {
                for (int j = 0; j < k; ++j) {
                    const int q = quantized(cellWeight(i, j));
                    record.weight[cellSlot(i, j)] = uint8_t(q);
                    rowEnd += q;
                }
                record.rowEnd[i] = uint16_t(rowEnd);
            }
            for (int i = k; i < 4; ++i) record.rowEnd[i] = uint16_t(rowEnd);
        }
    }
    // The texel-level CDFs of the inversion (header): each texel row's conditional CDF over its
    // columns, then the marginal over the rows' totals, all in double. A row (or the whole map) of
    // weight 0 gets a uniform CDF that keeps the search in bounds; the densities stay 0 for a
    // black map.
    const size_t cdfStride = size_t(width_) + 1;
    columnCdf_.assign(cdfStride * size_t(height_), 0.0);
    columnGuide_.assign(texelCount, 0u);
    std::vector<double> rowWeight(size_t(height_), 0.0);
    for (int y = 0; y < height_; ++y) {
        const double* w = &texelWeight[size_t(y) * size_t(width_)];
        for (int x = 0; x < width_; ++x) rowWeight[size_t(y)] += w[x];
        buildGuidedCdf(w, width_, &columnCdf_[size_t(y) * cdfStride],
                       &columnGuide_[size_t(y) * size_t(width_)]);
    }
    rowCdf_.assign(size_t(height_) + 1, 0.0);
    rowGuide_.assign(size_t(height_), 0u);
    buildGuidedCdf(rowWeight.data(), height_, rowCdf_.data(), rowGuide_.data());
    texelDensityUv_.assign(texelCount, 0.0f);
    // A black map: sample() reports pdf 0, pdf() and misDensityUv() return 0.
    if (!(total > 0.0)) return;
    // Each texel's probability, the product of its two intervals, as a density over its uv area,
    // shared out over its cells by weight: cell c's density is densityPerWeight weight[c].
    const double texelsPerUv = double(texelCount);
    const double cellsPerTexel = double(k * k);
    for (int y = 0; y < height_; ++y) {
        const double rowWidth = rowCdf_[size_t(y) + 1] - rowCdf_[size_t(y)];
        const double* cdf = &columnCdf_[size_t(y) * cdfStride];
        for (int x = 0; x < width_; ++x) {
            TexelCells& record = texelCells_[size_t(y) * size_t(width_) + size_t(x)];
            const double texelDensityUv = rowWidth * (cdf[x + 1] - cdf[x]) * texelsPerUv;
            texelDensityUv_[size_t(y) * size_t(width_) + size_t(x)] = float(texelDensityUv);
            record.densityPerWeight =
                float(texelDensityUv * cellsPerTexel / double(record.rowEnd[3]));
        }
    }
}

}  // namespace pbr::trace
