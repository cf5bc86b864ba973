// ms_texture.h — energy.glsl's table on the GPU: the numbers of pbr::msTable() (the one source,
// built on the CPU) uploaded unchanged as a 32x32 RG32F texture. Every GPU stage that includes
// shared/bsdf.glsl defines, before the include,
//     uniform sampler2D uMsTable;
//     vec2 msTableTexel(int ix, int iy) { return texelFetch(uMsTable, ivec2(ix, iy), 0).xy; }
#pragma once

#include "gl/gl_objects.h"

namespace pbr::ibl {

gl::Texture uploadMsTable();

}  // namespace pbr::ibl
