// shading.h — the C++ side of shaders/shared/: the very same source the GLSL stages include,
// compiled with GLM inside namespace pbr::shading. Nothing here re-implements a formula.
#pragma once

#include "shared/bridge.glsl"

namespace pbr::shading {
using namespace glm;
using glm::uint;

// Host hook of energy.glsl: the multiple-scattering table, built once from the shared
// ggxSingleScatterAlbedo (ms_table.cpp).
vec2 msTableTexel(int ix, int iy);

#include "shared/bsdf.glsl"
#include "shared/color.glsl"
#include "shared/equirect.glsl"
#include "shared/tonemap.glsl"
}  // namespace pbr::shading
