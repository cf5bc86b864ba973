// shading.h — the C++ side of shaders/shared/: the very same source the GLSL stages include,
// compiled with GLM inside namespace pbr::shading. Nothing here re-implements a formula.
#pragma once

#include "shared/bridge.glsl"

namespace pbr::shading {
using namespace glm;
using glm::uint;

// Host hook of energy.glsl: the multiple-scattering table, built once from the shared
// ggxSingleScatterAlbedo (ms_table.cpp). Defined here, over the array ms_table.cpp holds, so
// that the compiler inlines the four texel reads of every lookup on the path tracer's hot path.
extern const vec2 msTableData[];  // row-major MS_TABLE_SIZE^2 texels (energy.glsl)
inline vec2 msTableTexel(int ix, int iy);

#include "shared/bsdf.glsl"
#include "shared/color.glsl"
#include "shared/equirect.glsl"
#include "shared/sphere.glsl"
#include "shared/tonemap.glsl"

inline vec2 msTableTexel(int ix, int iy) {
    return msTableData[iy * MS_TABLE_SIZE + ix];
}
}  // namespace pbr::shading
