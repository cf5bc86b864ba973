#include "ibl/readback.h"

namespace pbr::ibl {

namespace {

Image readLayer(GLuint texture, int level, int layer) {
    GLint width = 0, height = 0;
    glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_WIDTH, &width);
    glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_HEIGHT, &height);
    Image image(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureSubImage(texture, level, 0, 0, layer, width, height, 1, GL_RGBA, GL_FLOAT,
                         static_cast<GLsizei>(image.pixels.size() * sizeof(glm::vec4)),
                         image.pixels.data());
    return image;
}

}  // namespace

Image readTexture2D(GLuint texture, int level) {
    return readLayer(texture, level, 0);
}

Image readCubeFace(GLuint texture, int face, int level) {
    return readLayer(texture, level, face);
}

}  // namespace pbr::ibl
