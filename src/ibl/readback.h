// readback.h — GPU textures back into pbr::Image (RGBA float), for `pbrview ibl`, the tests and
// the renderer's output. Texel row 0 (t = 0) becomes image row 0.
#pragma once

#include <glad/gl.h>

#include "image/image.h"

namespace pbr::ibl {

// A 2D texture's mip `level`.
Image readTexture2D(GLuint texture, int level);
// One face (0..5 = +X, -X, +Y, -Y, +Z, -Z) of a cube map's mip `level`, in GL's texel order.
Image readCubeFace(GLuint texture, int face, int level);

}  // namespace pbr::ibl
