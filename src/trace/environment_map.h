// environment_map.h — the path tracer's view of an equirectangular environment: a filtered
// radiance lookup and an importance sampler with its density.
//
// Lookup filter: bilinear between the equirect texel centres ((i + 0.5) / W, (j + 0.5) / H),
// wrapping around in u and clamping in v. It is what the rasterizer's level 0 sees: its
// equirect -> cube conversion samples the equirect bilinearly with the same wrap/clamp.
//
// Sampling: a piecewise-constant 2D density over the texels (pbrt-v4's PiecewiseConstant2D over
// an ImageInfiniteLight) with texel weight = mean luminance of the bilinear radiance over the
// texel x sin(theta at the texel centre), so that the uv density follows L sin(theta), i.e. the
// radiance per solid angle. The mean of the bilinear interpolant over a texel is the separable
// filter (1/8, 3/4, 1/8) of the texel and its neighbours; it is > 0 wherever the interpolated
// radiance is, so light sampling alone is unbiased. The discrete texel choice is drawn in O(1)
// with Walker's alias method (Vose 1991), then the position inside the texel uniformly.
// Density per solid angle: pdf = pdf_uv / (2 pi^2 sin(theta)) (equirectSolidAngleDensity).
//
// Directions map to uv with the rasterizer's equirectUvFromDirection (equirect.glsl).
//
// All directions here are in the map's own frame; the integrator applies the scene's rotation
// (rotateY of shared equirect.glsl).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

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
    float pdf;  // of sample(), per unit solid angle
};

class EnvironmentMap {
  public:
    // Copies the rgb of `equirect` (negative and non-finite texels become 0). Throws pbr::Error
    // for an empty image.
    explicit EnvironmentMap(const Image& equirect);

    int width() const { return width_; }
    int height() const { return height_; }

    // Bilinear radiance at a map-frame direction / at equirect uv.
    glm::vec3 lookup(glm::vec3 direction) const;
    glm::vec3 lookupUv(glm::vec2 uv) const;

    // Draws a direction with the density above from a 32-bit random integer (texel choice) and
    // three uniforms in [0, 1) (alias test, position in the texel).
    EnvironmentSample sample(uint32_t bits, float uAlias, float uX, float uY) const;
    // sample() without the radiance lookup, for callers that may discard the direction first
    // (below the surface, occluded): sample() = sampleDirection() + lookupUv(uv) where pdf > 0.
    EnvironmentSample sampleDirection(uint32_t bits, float uAlias, float uX, float uY) const;
    float pdf(glm::vec3 direction) const;
    // lookup() and pdf() of one direction at once (one equirect mapping).
    EnvironmentLookup lookupWithPdf(glm::vec3 direction) const;

  private:
    float pdfUv(glm::vec2 uv, float sinTheta) const;  // per unit solid angle, at equirect uv

    int width_;
    int height_;
    std::vector<glm::vec3> texels_;  // (W + 1) x (H + 1), padded for lookupUv (constructor)
    std::vector<float> pdfUv_;       // per texel: density per unit uv area
    // Walker's alias table as sample() reads it, packed so that one draw touches one entry
    // (one cache line, where separate probability, alias and density arrays cost three misses): the
    // texel's own and its alias's density and position (x | y << 16; sides are at most
    // kMaxImageSide = 16384).
    struct AliasEntry {
        float probability;
        float pdfUv[2];
        uint32_t texel[2];
    };
    std::vector<AliasEntry> aliasTable_;
    void packAliasTable(const std::vector<float>& probability, const std::vector<uint32_t>& alias);
};

}  // namespace pbr::trace
