// environment_map.h — the path tracer's view of an equirectangular environment: a filtered
// radiance lookup and an importance sampler with its density.
//
// Lookup filter: bilinear between the equirect texel centres ((i + 0.5) / W, (j + 0.5) / H),
// wrapping around in u and clamping in v. It is what the rasterizer's level 0 sees: its
// equirect -> cube conversion samples the equirect bilinearly with the same wrap/clamp.
//
// Sampling: a piecewise-constant 2D density (pbrt-v4's PiecewiseConstant2D over an
// ImageInfiniteLight) over a grid of cells finer than the texels (up to 4 x 4 per texel,
// cellsPerTexelShift in environment_map.cpp), each cell weighted by the mean luminance of the
// bilinear radiance over it x sin(theta at its centre), so that the uv density follows
// L sin(theta), i.e. the radiance per solid angle. The mean of the bilinear interpolant over a
// cell is a separable filter of the texel and its neighbours (1/8, 3/4, 1/8 for a whole texel);
// it is > 0 wherever the interpolated radiance is, so light sampling alone is unbiased. Cells
// rather than texels: at one cell per texel the edges of small bright lights, bright on one side
// of a texel and dark on the other, made L / pdf swing across the texel (noise at 16/64/256 spp,
// matte_white studio: 0.0781/0.0306/0.0142 at 1 cell, 0.0541/0.0188/0.0068 at 4x4).
//
// Two levels, so that the tables stay small: a texel is drawn with the probability of its cells'
// total weight, then one of its cells with the cells' weights quantized to 8 bits against the
// texel's brightest (a weight > 0 stays >= 1, so every cell the radiance reaches can be drawn).
// The density is the product of the two probabilities, the one sample() draws with. A single
// level over the whole grid (2048 x 1024 cells for a 512 x 256 map: its CDFs, guide and density
// 34 MB) missed the caches on most light samples and on every MIS density lookup: perf put 40%
// of a sphere path's time on those loads, and the same paths at one cell per texel ran about
// 1.5x as fast.
//
// One 2D point draws a direction by inverting CDFs (pbrt-v4 PiecewiseConstant2D::Sample): its y
// picks the texel row from the marginal CDF, its x the column from that row's conditional CDF;
// each coordinate's offset inside the interval it fell in then picks the cell row (y) and the
// cell in that row (x) within the texel the same way, and what is left of the offsets is the
// position inside the cell. The inversion is monotone in each coordinate, so the stratification
// of the sampler's 2D points carries over to the directions (Walker's alias method, used before,
// scrambled the texel choice and took four numbers). Each texel-level inversion starts from a
// guide table (Chen and Asau 1974, "indexed search"): guide[k] is the interval that holds
// (k - 1) / G, so the forward search walks about one interval. The CDFs are doubles: near the end
// of a float CDF (values ~1, spacing 6e-8) a dim texel's interval would round to nothing and
// never be drawn although its density is > 0.
//
// Density per solid angle: pdf = pdf_uv / (2 pi^2 sin(theta)) (equirectSolidAngleDensity); a
// cell's pdf_uv is the cell count times its probability: the product of its texel's two CDF
// intervals and its own quantized weight over the texel's total.
//
// MIS weights (misDensityUv) use the texel-level density, P(texel) over the texel's solid angle,
// from a 0.5 MB table, not the cell density: a BSDF-sampled escape then reads the radiance texels
// and that table (2.1 MB for a 512 x 256 map) instead of also the 4 MB of cell records, which
// with the texels outgrew the ~4 MB of last-level cache the development machine gives a process
// (a pointer chase there: 26 ns per load over 4 MB, 143 ns over 5 MB). The weights stay valid:
// the light sample's estimate still divides by the exact density, and weights need only sum to 1
// wherever the integrand is nonzero (Veach 1997, ch. 9), which they do since both strategies'
// weights use the same function of the direction. That density is 0 only on texels of
// probability 0, where pdf() is 0 too; where pdf() is 0 inside a drawn texel (a cell of weight 0)
// the radiance is 0 over the whole cell (its weight is the cell's mean luminance), so the escape
// adds nothing there whatever its weight. Noise at equal spp rose by 1.2% on the canonical sphere
// and 0.4% on the shader ball; paths per second rose 9-14% and 1-6% (README, Benchmarks).
//
// Directions map to uv with the rasterizer's equirectUvFromDirection (equirect.glsl).
//
// All directions here are in the map's own frame; the integrator applies the scene's rotation
// (rotateY of shared equirect.glsl).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/shading.h"
#include "image/image.h"

namespace pbr::trace {

struct EnvironmentSample {
    glm::vec3 direction;  // unit, map frame
    glm::vec3 radiance;   // sampleDirection() leaves it 0: lookupUv(uv) gives it when needed
    float pdf;            // per unit solid angle; 0 = no sample (a black map)
    glm::vec2 uv;         // equirect coordinates of direction
};

struct EnvironmentLookup {
    glm::vec3 radiance;
    float pdf;  // per unit solid angle: the MIS density (misDensityUv)
};

class EnvironmentMap {
  public:
    // Copies the rgb of `equirect` (negative and non-finite texels become 0). Throws pbr::Error
    // for an empty image.
    explicit EnvironmentMap(const Image& equirect);

    int width() const { return width_; }
    int height() const { return height_; }
    // The sampling density's grid of cells (the header's note): cellsX() x cellsY() over [0, 1]^2.
    int cellsX() const { return cellsX_; }
    int cellsY() const { return cellsY_; }

    // Bilinear radiance at a map-frame direction / at equirect uv.
    glm::vec3 lookup(glm::vec3 direction) const;
    glm::vec3 lookupUv(glm::vec2 uv) const;

    // Draws a direction with the density above from a point of [0, 1)^2 (x: the column and the
    // position across it, y: the row and the position down it).
    EnvironmentSample sample(glm::vec2 u) const;
    // sample() without the radiance lookup, for callers that may discard the direction first
    // (below the surface, occluded): sample() = sampleDirection() + lookupUv(uv) where pdf > 0.
    EnvironmentSample sampleDirection(glm::vec2 u) const;
    float pdf(glm::vec3 direction) const;
    // The light strategy's density as MIS weights it (the header's note): per unit solid angle,
    // at equirect uv with sin(theta) of its direction. 0 exactly where pdf() is 0 for a whole
    // texel; the same as pdf() averaged over each texel.
    float misDensityUv(glm::vec2 uv, float sinTheta) const;
    // lookup() and misDensityUv() of one direction at once (one equirect mapping).
    EnvironmentLookup lookupWithMisDensity(glm::vec3 direction) const;

  private:
    float pdfUv(glm::vec2 uv, float sinTheta) const;  // per unit solid angle, at equirect uv

    // Per texel, the second level of the density (the header's note), in one 32-byte record so
    // that a density lookup reads one cache line: its cells' quantized weights (cell row i,
    // column j at i * k + j), and the density per unit uv that a unit of weight stands for.
    struct alignas(32) TexelCells {
        // P(texel) W H k^2 / rowEnd[3], rounded once (constructor): the texel's density over
        // its uv area shared out by weight, a product per lookup instead of a division.
        float densityPerWeight;
        // Prefix sums of the cell rows' weights, padded with the total past row k - 1 (so that
        // invertSmallCdf always reads four; rowEnd[3] = the total whatever k is).
        uint16_t rowEnd[4];
        uint8_t weight[16];  // k x k used
    };
    static_assert(sizeof(TexelCells) == 32);
    // The slot in TexelCells::weight of the texel's cell (row, column), each in [0, k).
    int cellSlot(int row, int column) const { return (row << cellShift_) + column; }
    // The density per unit uv of a texel's cell at `slot` (the same arithmetic for sample and
    // pdf).
    static float cellDensityUv(const TexelCells& cells, int slot) {
        return cells.densityPerWeight * float(cells.weight[slot]);
    }

    int width_;
    int height_;
    int cellShift_;  // log2 k, k the cells per texel side (cellsPerTexelShift)
    int cellsX_;     // the density's grid, W k x H k
    int cellsY_;
    std::vector<glm::vec3> texels_;       // (W + 1) x (H + 1), padded for lookupUv (constructor)
    std::vector<TexelCells> texelCells_;  // W x H
    std::vector<float> texelDensityUv_;   // W x H: P(texel) W H, misDensityUv's per unit uv
    // The texel-level inversion's tables (the header's note): the marginal CDF over texel rows
    // (H + 1 values, 0 to 1) and its guide (H entries), each row's conditional CDF (W + 1 values
    // per row) and guide (W entries per row).
    std::vector<double> rowCdf_;
    std::vector<uint16_t> rowGuide_;
    std::vector<double> columnCdf_;
    std::vector<uint16_t> columnGuide_;

    // sampleDirection's angles without sin/cos calls: a cell's centre angles from these tables,
    // turned by the small offset inside the cell (smallAngleSinCos). Only where the offsets stay
    // within the polynomial's range (cellsX >= 16, cellsY >= 8); other maps take sin and cos.
    bool angleTables_ = false;
    std::vector<glm::vec2> rowAngles_;     // per cell row: sin, cos of theta at its centre
    std::vector<glm::vec2> columnAngles_;  // per cell column: sin, cos of phi at its centre
};

// sin(theta) of a unit map-frame direction (theta from +y, equirect.glsl): sqrt(x^2 + z^2), no
// sin(v pi) after the uv mapping. The one form every density of a direction uses, so that the
// MIS weights of both strategies are the same function of it.
inline float sinThetaOfDirection(glm::vec3 direction) {
    return std::sqrt(direction.x * direction.x + direction.z * direction.z);
}

// sin and cos of |a| <= pi / 16 by their Taylor series (to a^7 and a^8: the remainders are below
// 1e-11 relative, far under float rounding), where libm's sincosf is a call of ~45 instructions
// plus its range reduction.
inline glm::vec2 smallAngleSinCos(float a) {
    float a2 = a * a;
    float s = a * (1.0f + a2 * (-1.0f / 6.0f + a2 * (1.0f / 120.0f + a2 * (-1.0f / 5040.0f))));
    float c =
        1.0f + a2 * (-0.5f + a2 * (1.0f / 24.0f + a2 * (-1.0f / 720.0f + a2 * (1.0f / 40320.0f))));
    return glm::vec2(s, c);
}

// The per-ray functions are inline: the path integrator's flattened loop takes them in, with
// no call or EnvironmentSample copy per use.
inline glm::vec3 EnvironmentMap::lookupUv(glm::vec2 uv) const {
    float fx = uv.x * float(width_) - 0.5f;
    float fy = uv.y * float(height_) - 0.5f;
    // floor(fx) by truncation and one correction where |fx| < 2^23 (every fx a direction gives:
    // u in [0, 1]), exact there and a third of the instructions of SSE2's inline std::floor.
    float x0f, tx;
    if (std::abs(fx) < 8388608.0f) {
        x0f = float(int(fx));
        if (x0f > fx) x0f -= 1.0f;
        tx = fx - x0f;
    } else {
        // NaN (a NaN uv) or |fx| >= 2^23: int(fx) would be undefined from 2^31 on (C++
        // [conv.fpint]) and read out of bounds for NaN. A float of magnitude >= 2^23 is an integer,
        // so floor(fmod(fx, W)) is the exact wrapped texel (the remainder int(fx) % W gave) and tx
        // is 0, as fx - floor(fx) was; a NaN or an infinity takes texel 0.
        x0f = std::isfinite(fx) ? std::floor(std::fmod(fx, float(width_))) : 0.0f;
        tx = 0.0f;
    }
    // Wrap in u (any number of periods), clamp in v. Directions give u in [0, 1], so x0 is in
    // [-1, W - 1] and one compare does; the integer division only serves other uv.
    int x0 = int(x0f);
    if (x0 < 0) x0 += width_;
    if (x0 < 0 || x0 >= width_) {
        x0 = int(x0f) % width_;
        if (x0 < 0) x0 += width_;
    }
    // glm::clamp passes a NaN through (its min/max compare false) and int(NaN) is undefined: the
    // compare below sends NaN to row 0, and equals the clamp on every other value.
    fy = fy > 0.0f ? std::min(fy, float(height_ - 1)) : 0.0f;
    int y0 = int(fy);
    float ty = fy - float(y0);
    // The padding (constructor) holds texel x0 + 1 = W as column 0 and row y0 + 1 = H as row
    // H - 1.
    const size_t stride = size_t(width_) + 1;
    const glm::vec3* r0 = &texels_[size_t(y0) * stride + size_t(x0)];
    const glm::vec3* r1 = r0 + stride;
    glm::vec3 top = r0[0] + tx * (r0[1] - r0[0]);
    glm::vec3 bottom = r1[0] + tx * (r1[1] - r1[0]);
    return top + ty * (bottom - top);
}

inline glm::vec3 EnvironmentMap::lookup(glm::vec3 direction) const {
    return lookupUv(shading::equirectUvFromDirection(direction));
}

inline EnvironmentSample EnvironmentMap::sample(glm::vec2 u) const {
    EnvironmentSample s = sampleDirection(u);
    if (s.pdf > 0.0f) s.radiance = lookupUv(s.uv);
    return s;
}

// The largest float below 1: an offset that rounds up to 1 is clamped to it.
constexpr float kOneMinusEpsilon = 0.99999994f;

// The interval i of the CDF `cdf` (n + 1 nondecreasing values from 0 to 1) with
// cdf[i] <= u < cdf[i + 1], from its guide table, and u's offset in it ([0, 1)) and its width.
// Intervals of width 0 are never returned: u >= cdf[i] = cdf[i + 1] walks on.
struct CdfInterval {
    int index;
    float offset;
    double width;
};
inline CdfInterval invertGuidedCdf(const double* cdf, const uint16_t* guide, int n, float u) {
    const double ud = double(u);
    int i = int(guide[std::min(int(u * float(n)), n - 1)]);
    while (cdf[i + 1] <= ud) ++i;
    const double width = cdf[i + 1] - cdf[i];
    // The quotient may round up to 1 for u just below cdf[i + 1].
    const float offset = std::min(float((ud - cdf[i]) / width), kOneMinusEpsilon);
    return CdfInterval{i, offset, width};
}

// The interval of at most 4 integer weights (prefix sums end[0..4), padded with the total past
// the last weight, so end[3] = total > 0) that u in [0, 1) falls in, and u's offset in it: the
// first level's inversion, in small. Intervals of weight 0 are never returned (their end equals
// the one before), nor the padding's (u total stays below the total). Branch-free, and always
// four entries, so that the compiler unrolls it: the count of ends at or below u total (a loop
// over the weights a texel has cost 30 instructions per call, callgrind).
struct SmallInterval {
    int index;
    float offset;
};
inline SmallInterval invertSmallCdf(const uint16_t* end, float u) {
    const float total = float(end[3]);
    // u total may round up to total (u < 1): keep it below, where the last weight > 0 ends.
    const float target = std::min(u * total, total * kOneMinusEpsilon);
    // The interval's ends from a table, not selects on the index (GCC compiled those into
    // branches, which u makes random).
    const float ends[5] = {0.0f, float(end[0]), float(end[1]), float(end[2]), total};
    const int index =
        (ends[1] <= target ? 1 : 0) + (ends[2] <= target ? 1 : 0) + (ends[3] <= target ? 1 : 0);
    const float start = ends[index];
    const float offset = (target - start) / (ends[index + 1] - start);
    return SmallInterval{index, std::min(offset, kOneMinusEpsilon)};
}

inline EnvironmentSample EnvironmentMap::sampleDirection(glm::vec2 u) const {
    EnvironmentSample s;
    const CdfInterval row = invertGuidedCdf(rowCdf_.data(), rowGuide_.data(), height_, u.y);
    const size_t ty = size_t(row.index);
    const CdfInterval column = invertGuidedCdf(&columnCdf_[ty * (size_t(width_) + 1)],
                                               &columnGuide_[ty * size_t(width_)], width_, u.x);
    const size_t tx = size_t(column.index);
    const TexelCells& cells = texelCells_[ty * size_t(width_) + tx];
    // The cell row from y's offset, then the cell in that row from x's.
    const int k = 1 << cellShift_;
    const SmallInterval cellRow = invertSmallCdf(cells.rowEnd, row.offset);
    // The cell row's prefix sums, padded with its total as rowEnd is (the slots past column
    // k - 1 hold other rows' weights: they are not added).
    uint16_t columnEnd[4];
    int sum = 0;
    for (int j = 0; j < 4; ++j) {
        sum += j < k ? cells.weight[cellSlot(cellRow.index, j)] : 0;
        columnEnd[j] = uint16_t(sum);
    }
    const SmallInterval cellColumn = invertSmallCdf(columnEnd, column.offset);
    const size_t x = (tx << cellShift_) + size_t(cellColumn.index);
    const size_t y = (ty << cellShift_) + size_t(cellRow.index);
    const float uX = cellColumn.offset, uY = cellRow.offset;
    const float pdfUv = cellDensityUv(cells, cellSlot(cellRow.index, cellColumn.index));
    glm::vec2 uv((float(x) + uX) / float(cellsX_), (float(y) + uY) / float(cellsY_));
    float jacobian;
    if (angleTables_) {
        // theta = theta_centre + e and phi = phi_centre + d with |e| <= pi / (2 cellsY) and
        // |d| <= pi / cellsX (a cell's centre): the angle-sum identities on the centre's tabled sin
        // and cos. The same direction as equirectDirectionFromUv(uv) to a few ulps (EnvironmentMap
        // test).
        const glm::vec2 rowAngles = rowAngles_[y];
        const glm::vec2 columnAngles = columnAngles_[x];
        const glm::vec2 e = smallAngleSinCos((uY - 0.5f) * (shading::PI / float(cellsY_)));
        const glm::vec2 d = smallAngleSinCos((uX - 0.5f) * (shading::TWO_PI / float(cellsX_)));
        float sinTheta = rowAngles.x * e.y + rowAngles.y * e.x;
        float cosTheta = rowAngles.y * e.y - rowAngles.x * e.x;
        float sinPhi = columnAngles.x * d.y + columnAngles.y * d.x;
        float cosPhi = columnAngles.y * d.y - columnAngles.x * d.x;
        s.direction = shading::equirectDirectionFromAngles(sinTheta, cosTheta, sinPhi, cosPhi);
        jacobian = shading::equirectSolidAngleDensityFromSin(sinTheta);
    } else {
        s.direction = shading::equirectDirectionFromUv(uv);
        jacobian = shading::equirectSolidAngleDensity(uv.y);
    }
    s.uv = uv;
    s.radiance = glm::vec3(0.0f);
    s.pdf = 0.0f;
    if (!(pdfUv > 0.0f) || !(jacobian > 0.0f)) return s;
    s.pdf = pdfUv / jacobian;
    return s;
}

inline float EnvironmentMap::pdfUv(glm::vec2 uv, float sinTheta) const {
    int x = glm::clamp(int(uv.x * float(cellsX_)), 0, cellsX_ - 1);
    int y = glm::clamp(int(uv.y * float(cellsY_)), 0, cellsY_ - 1);
    float jacobian = shading::equirectSolidAngleDensityFromSin(sinTheta);
    if (!(jacobian > 0.0f)) return 0.0f;
    const int mask = (1 << cellShift_) - 1;
    const TexelCells& cells =
        texelCells_[size_t(y >> cellShift_) * size_t(width_) + size_t(x >> cellShift_)];
    return cellDensityUv(cells, cellSlot(y & mask, x & mask)) / jacobian;
}

inline float EnvironmentMap::pdf(glm::vec3 direction) const {
    return pdfUv(shading::equirectUvFromDirection(direction), sinThetaOfDirection(direction));
}

inline float EnvironmentMap::misDensityUv(glm::vec2 uv, float sinTheta) const {
    int x = glm::clamp(int(uv.x * float(width_)), 0, width_ - 1);
    int y = glm::clamp(int(uv.y * float(height_)), 0, height_ - 1);
    float jacobian = shading::equirectSolidAngleDensityFromSin(sinTheta);
    if (!(jacobian > 0.0f)) return 0.0f;
    return texelDensityUv_[size_t(y) * size_t(width_) + size_t(x)] / jacobian;
}

inline EnvironmentLookup EnvironmentMap::lookupWithMisDensity(glm::vec3 direction) const {
    glm::vec2 uv = shading::equirectUvFromDirection(direction);
    return EnvironmentLookup{lookupUv(uv), misDensityUv(uv, sinThetaOfDirection(direction))};
}

}  // namespace pbr::trace
