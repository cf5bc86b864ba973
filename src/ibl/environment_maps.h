// environment_maps.h — the per-environment half of split-sum IBL, built on the GPU when an
// environment is set (never per frame): equirect -> cube with mips, the GGX-prefiltered specular
// cube mip chain (prefilter.frag) and the diffuse irradiance cube (irradiance.frag).
#pragma once

#include "gl/gl_objects.h"
#include "gl/program.h"
#include "image/image.h"

namespace pbr::ibl {

// Sizes chosen for llvmpipe on 2 cores (bench raster measures them): the 1k x 512 environments
// have 0.35 degree texels, matched by a 256^2 cube face; the prefiltered chain starts at 128^2
// (roughness 0, the mirror) and halves to 4^2 (roughness 1); FIS keeps 64 samples smooth.
struct IblSettings {
    int cubeSize = 256;
    int prefilterSize = 128;
    int prefilterLevels = 6;  // roughness of level i = i / (levels - 1)
    int prefilterSamples = 64;
    int irradianceSize = 16;
    int irradianceSamples = 256;
};

struct EnvironmentMaps {
    int width = 0, height = 0;  // the equirect's size
    gl::Texture equirect;       // RGBA32F 2D with mips, repeat in u (for the sharp skybox)
    gl::Texture cube;           // RGBA16F cube with mips, the FIS source
    gl::Texture prefiltered;    // RGBA16F cube, prefilterLevels mips
    gl::Texture irradiance;     // RGBA16F cube, E(n) / pi
    int cubeSize = 0, prefilterSize = 0, prefilterLevels = 0, irradianceSize = 0;
};

// Holds the compiled precompute programs, so that a second environment costs only the passes.
class IblBaker {
public:
    IblBaker();  // needs a current context
    EnvironmentMaps bake(const Image& equirect, const IblSettings& settings = {}) const;

private:
    gl::Program toCube_, prefilter_, irradiance_;
};

}  // namespace pbr::ibl
