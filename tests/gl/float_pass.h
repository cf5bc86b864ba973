// float_pass.h — what the GPU side of the parity tests shares: square RGBA32F input textures and
// one full-screen draw into float32 colour targets, read back (no rounding between the shader's
// value and the comparison).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_objects.h"

namespace pbr::test {

// A size x size RGBA32F texture holding `texels` (row-major, size * size of them).
gl::Texture uploadFloatTexture(const std::vector<glm::vec4>& texels, int size);

// Draws ibl/fullscreen.vert with the program in use (its inputs bound) into `targets` RGBA32F
// colour attachments of size x size and returns their texels; `what` names them in an error.
std::vector<std::vector<glm::vec4>> drawToFloatTargets(int size, int targets, const char* what);

}  // namespace pbr::test
