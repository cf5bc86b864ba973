// luts.h — the split-sum lookup tables (DFG scale/bias, diffuse/subsurface/sheen albedos,
// clearcoat albedo and what the coat takes from the base) on the GPU (lut.frag) and on the CPU
// from the same shared integrands (shaders/ibl/lut_integrands.glsl). Layout: see lut.frag; row
// j = j / (size - 1) in perceptual roughness (clearcoatGloss for the clearcoat albedo channel),
// column i = (i + 0.5) / size in NoV (lut_integrands.glsl: lutRoughness, lutNoV).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_objects.h"

namespace pbr::ibl {

struct LutSettings {
    // 32 x 32 texels at 256 Hammersley points: against 4096 points the DFG scale + bias differs
    // by at most 4.2e-3 (tests/ibl/lut_test.cpp measures it).
    int size = 32;
    int samples = 256;
};

struct CpuLuts {
    int size = 0;
    std::vector<glm::vec4> dfg;   // size * size, row-major from row 0 (roughness 0)
    std::vector<glm::vec4> coat;  // same layout
};

// Both computed from the same shared integrands; they agree to float rounding.
CpuLuts computeLutsCpu(const LutSettings& settings);

struct GpuLuts {
    int size = 0;
    gl::Texture dfg;   // RGBA32F, linear filtering, clamp to edge
    gl::Texture coat;  // RGBA32F, linear filtering, clamp to edge
};

// An empty size x size table texture as every LUT is sampled (RGBA32F, linear, clamp to edge).
gl::Texture createLutTexture(int size);

// Needs a current context; `msTable` is the texture of ms_texture.h (energy.glsl's hook).
GpuLuts computeLutsGpu(const LutSettings& settings, GLuint msTable);

// computeLutsCpu at the default LutSettings, computed at build time (lut_generator.cpp).
const CpuLuts& builtinLuts();
// Uploads CPU tables as the GPU pass lays them out (needs a current context).
GpuLuts uploadLuts(const CpuLuts& luts);
// What the renderer uses: the built-in tables at the default settings (no GPU pass, no shader
// compilation at start-up; tests/ibl/lut_test.cpp holds GPU and CPU to agreement), the GPU
// pass otherwise.
GpuLuts makeLuts(const LutSettings& settings, GLuint msTable);

}  // namespace pbr::ibl
