// closed_mesh.h — whether a mesh's back faces can ever be seen from outside it, so that the
// forward pass may cull them (on llvmpipe the sphere's back faces, shaded before the front faces
// hide them, were more than half of the frame).
#pragma once

#include "core/mesh.h"

namespace pbr::raster {

// True when the non-degenerate triangles, with vertices welded by exact position (UV seams
// duplicate vertices), form closed surfaces in which every edge is used exactly once in each
// direction, and every connected surface encloses positive volume with counter-clockwise (glTF)
// front faces. From an eye outside such a mesh the nearest surface along every ray is
// front-facing, so culling back faces changes no pixel.
bool isClosedOutward(const Mesh& mesh);

}  // namespace pbr::raster
