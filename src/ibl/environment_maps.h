// environment_maps.h — the per-environment half of split-sum IBL, built on the GPU when an
// environment is set (never per frame): equirect -> cube with mips, the GGX-prefiltered specular
// cube mip chain (prefilter.frag) and the diffuse irradiance cube with its moments
// (irradiance.frag). The
// prefiltered levels and the irradiance draw all six faces in one draw into a 2D face atlas and
// copy them into the cube: llvmpipe splits a draw into 64x64-pixel tiles and hands whole tiles to
// its threads, so a face of <= 64^2 drawn alone ran on one of the two threads.
#pragma once

#include <filesystem>
#include <vector>

#include "core/lap_clock.h"
#include "gl/gl_objects.h"
#include "gl/program.h"
#include "image/image.h"

namespace pbr::ibl {

// Sizes chosen for llvmpipe on 2 cores (bench raster measures them): the 1k x 512 environments
// have 0.35 degree texels, matched by a 256^2 cube face; the prefiltered chain starts at 128^2
// (roughness 0, the mirror) and halves to 4^2 (roughness 1).
struct IblSettings {
    int cubeSize = 256;
    int prefilterSize = 128;
    int prefilterLevels = 6;  // roughness of level i: prefilterLevelRoughness
    // Narrower lobes: a gridSize^2 quadrature over the lobe's support (prefilter.frag).
    int prefilterGridSize = 24;
    // Levels of at least this roughness are integrated exactly over the exactSourceSize mip
    // (prefilter.frag); the narrower ones by the grid quadrature, plus the tail over the
    // tailSourceSize mip from prefilterTailRoughness up.
    float prefilterExactRoughness = 0.3f;
    float prefilterTailRoughness = 0.1f;
    // Face sizes of the cube mips that the exact levels and the tails sum texel by texel
    // (texel_table.frag). 16^2 instead of 32^2 was measured 4-6x further from a brute-force sum
    // over the studio map (level 3: mean 1.1% vs 0.17%), so they stay at 32^2.
    int exactSourceSize = 32;
    int tailSourceSize = 32;
    // The tail summed hierarchically (prefilter.frag's hierarchicalTail): the tailSourceSize / 2
    // mip's texels count as one term where they lie wholly outside the window widened by
    // tailRefineMargin (tangent-plane units), their four children elsewhere. false: every texel.
    // Against the full sum: mean relative difference per face 3e-5 to 1.9e-3, worst texel 7e-3
    // (tests/ibl, studio and outdoor), level 2 about half the CPU time.
    bool hierarchicalTail = true;
    float tailRefineMargin = 0.0f;
    // 32^2 faces (5.6 -> 2.8 degree texels): the bilinear read of a 16^2 face lies above E(n)'s
    // kink where a small light sets (max(NoL, 0) is convex, a chord over it is too high): a
    // bright band across the studio sphere's diffuse. Table relMAE studio at 16/32/64:
    // matte_white 0.0101/0.0065/0.0056, skin 0.0283/0.0252/0.0244, red_plastic
    // 0.0416/0.0396/0.0392, rubber 0.0237/0.0223/0.0220, every other cell within 0.0003 (the
    // sheen's before its three reads: 0.0360/0.0332/0.0325). The same reads per pixel; the
    // bake's irradiance pass (bench raster --stages, load 2-4) 28-32 ms at 16^2, 99-121 ms at
    // 32^2 over every texel, 38-45 ms at 32^2 with hierarchicalIrradiance.
    int irradianceSize = 32;
    // Irradiance sums every texel of the cube mip of this face size (irradiance.frag); a 32^2 mip
    // has 3.6 degree texels, far below the cosine kernel's width. (16^2 was measured at a 35%
    // worst error on the studio map, against 7% for 32^2: its lights sit near some horizon.)
    int irradianceSourceSize = 32;
    // The irradiance sum over the coarse table (irradiance.frag's addCoarseSum: a far texel's 2x2
    // children as one term at their luminance centroid, the horizon's band child by child),
    // where irradianceSourceSize is the coarse table's children (32^2); false: every texel.
    bool hierarchicalIrradiance = true;
};

// Perceptual roughness of prefiltered level `level` of `levels`: (level / (levels - 1))^2, the
// inverse of ibl_shading.glsl's lod = sqrt(roughness) (levels - 1).
float prefilterLevelRoughness(int level, int levels);

struct EnvironmentMaps {
    int width = 0, height = 0;  // the equirect's size
    gl::Texture equirect;       // RGBA32F 2D with mips, repeat in u (for the sharp skybox)
    // RGBA16F cube with mips, the source of the prefilter and irradiance passes. Nothing samples
    // it after the bake, so an environment loaded from the IBL cache (ibl_cache.h) has none.
    gl::Texture cube;
    gl::Texture prefiltered;  // RGBA16F cube, prefilterLevels mips
    gl::Texture irradiance;   // RGBA16F cube, E(n) / pi
    // RGBA16F cubes of irradianceSize, baked in the irradiance's sum (irradiance.frag): the
    // moments that give Burley's diffuse lobe exactly (shared/diffuse_moments.glsl), per pi, of
    // the luminance: [0] = (M0 world vector, E_F), [1] = (M_F world vector, 1).
    gl::Texture diffuseMoments[2];
    int cubeSize = 0, prefilterSize = 0, prefilterLevels = 0, irradianceSize = 0;
};

// The sizes bake() gives an equirect of `width` x `height` baked with `settings` (no textures):
// the one place that clamps prefilterLevels to the mip chain, so that the IBL cache's check of an
// entry's header (ibl_cache.cpp) demands exactly what a bake would have written.
EnvironmentMaps bakeLayout(int width, int height, const IblSettings& settings);

// Levels of a full mip chain whose largest side is `size` (1 for size 1).
int mipCount(int size);

// Creates the equirect, prefiltered and irradiance textures of `maps` (storage and sampling
// parameters) for the sizes it holds: what bake() fills, and what the IBL cache (ibl_cache.h)
// uploads a stored bake into, so that a cached environment samples exactly as a baked one.
void allocateEnvironmentTextures(EnvironmentMaps& maps);

// The time of each pass of one bake, each ended by glFinish (only when asked for: the finishes
// keep llvmpipe from overlapping passes). `pbrview bench raster` prints them. CPU time is the
// process's (llvmpipe's threads included), the figure that other processes disturb least.
using StageTime = LapTime;
struct BakeTimings {
    StageTime upload;                  // equirect upload and its mips
    StageTime cube;                    // equirect -> cube and its mips
    std::vector<StageTime> prefilter;  // per prefiltered level
    StageTime irradiance;
};

// Holds the compiled precompute programs, so that a second environment costs only the passes.
class IblBaker {
  public:
    IblBaker();  // needs a current context
    EnvironmentMaps bake(const Image& equirect, const IblSettings& settings = {},
                         BakeTimings* timings = nullptr) const;
    // Every shader file the programs are built from (relative to shaders/), for the IBL cache's
    // key: a change to any of them (or to what they include) must miss.
    static std::vector<std::filesystem::path> shaderFiles();

  private:
    gl::Program toCube_, prefilter_, irradiance_, texelTable_;
};

}  // namespace pbr::ibl
