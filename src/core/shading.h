// shading.h — the C++ side of shaders/shared/: the very same source the GLSL stages include,
// compiled with GLM inside namespace pbr::shading. Nothing here re-implements a formula.
#pragma once

#include <cmath>

#include "shared/bridge.glsl"

namespace pbr::shading {
using namespace glm;
using glm::uint;

// GLM's scalar abs is `x >= 0 ? x : -x`, which GCC compiles into a branch where the sign is
// random (the equirect mapping of a path's escape direction: a mispredicted branch about every
// other call, cachegrind's branch simulation); fabs clears the sign bit, as GPUs do. They differ
// only in the sign of a zero result (GLM keeps -0). Shared code's abs of a float finds this
// overload first; abs of a vector still finds GLM's (argument-dependent lookup).
inline float abs(float x) {
    return std::fabs(x);
}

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
