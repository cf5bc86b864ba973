#include "ibl/ms_texture.h"

#include "core/ms_table.h"

namespace pbr::ibl {

gl::Texture uploadMsTable() {
    const MsTable& table = msTable();
    gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(texture.id(), 1, GL_RG32F, shading::MS_TABLE_SIZE, shading::MS_TABLE_SIZE);
    // Row iy of the table is texel row iy, so texelFetch(ivec2(ix, iy)) reads texels[iy * N + ix].
    glTextureSubImage2D(texture.id(), 0, 0, 0, shading::MS_TABLE_SIZE, shading::MS_TABLE_SIZE,
                        GL_RG, GL_FLOAT, table.texels.data());
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
}

}  // namespace pbr::ibl
