#include "ibl/environment_maps.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace pbr::ibl {

namespace {

int mipCount(int size) {
    int levels = 1;
    while ((size >>= 1) > 0) ++levels;
    return levels;
}

gl::Texture cubeTexture(int size, int levels) {
    gl::Texture texture = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    // Half floats: 10-bit mantissa (~1e-3 relative) is below what the split sum itself misses,
    // and halves the memory traffic of llvmpipe's texture fetches.
    glTextureStorage2D(texture.id(), levels, GL_RGBA16F, size, size);
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER,
                        levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return texture;
}

// Draws the full-screen triangle into every face of `cube` at `level` with `program` in use.
void drawFaces(GLuint fbo, GLuint cube, int level, int size, const gl::Program& program) {
    glViewport(0, 0, size, size);
    program.set("uSize", static_cast<float>(size));
    for (int face = 0; face < 6; ++face) {
        glNamedFramebufferTextureLayer(fbo, GL_COLOR_ATTACHMENT0, cube, level, face);
        gl::checkFramebuffer("an environment cube face");
        program.set("uFace", face);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
}

}  // namespace

float prefilterLevelRoughness(int level, int levels) {
    if (levels < 2) return 0.0f;
    float t = static_cast<float>(level) / static_cast<float>(levels - 1);
    return t * t;
}

IblBaker::IblBaker()
    : toCube_({{GL_VERTEX_SHADER, "ibl/fullscreen.vert"},
               {GL_FRAGMENT_SHADER, "ibl/equirect_to_cube.frag"}}),
      prefilter_(
          {{GL_VERTEX_SHADER, "ibl/fullscreen.vert"}, {GL_FRAGMENT_SHADER, "ibl/prefilter.frag"}}),
      irradiance_({{GL_VERTEX_SHADER, "ibl/fullscreen.vert"},
                   {GL_FRAGMENT_SHADER, "ibl/irradiance.frag"}}) {}

EnvironmentMaps IblBaker::bake(const Image& equirect, const IblSettings& settings) const {
    if (equirect.width < 2 || equirect.height < 1 ||
        equirect.pixels.size() != static_cast<size_t>(equirect.width) * equirect.height)
        throw Error("environment image is empty or malformed");
    EnvironmentMaps maps;
    maps.width = equirect.width;
    maps.height = equirect.height;
    maps.cubeSize = settings.cubeSize;
    maps.prefilterSize = settings.prefilterSize;
    maps.prefilterLevels = std::min(settings.prefilterLevels, mipCount(settings.prefilterSize));
    maps.irradianceSize = settings.irradianceSize;

    // Equirect: image row 0 (the top, v = 0 at +Y) is texture row 0, so texture t = v.
    int equirectLevels = mipCount(std::max(equirect.width, equirect.height));
    maps.equirect = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(maps.equirect.id(), equirectLevels, GL_RGBA32F, equirect.width,
                       equirect.height);
    glTextureSubImage2D(maps.equirect.id(), 0, 0, 0, equirect.width, equirect.height, GL_RGBA,
                        GL_FLOAT, equirect.pixels.data());
    glGenerateTextureMipmap(maps.equirect.id());
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    gl::Framebuffer fbo = gl::createFramebuffer();
    gl::VertexArray vao = gl::createVertexArray();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glBindVertexArray(vao.id());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);

    // 1. Equirect -> cube, then its mip chain (the FIS source).
    int cubeLevels = mipCount(settings.cubeSize);
    maps.cube = cubeTexture(settings.cubeSize, cubeLevels);
    toCube_.use();
    toCube_.set("uEquirect", 0);
    glBindTextureUnit(0, maps.equirect.id());
    // A cube face spans 90 degrees = a quarter of the equirect's width.
    float sourceLod = std::max(0.0f, std::log2(static_cast<float>(equirect.width) /
                                               (4.0f * static_cast<float>(settings.cubeSize))));
    toCube_.set("uSourceLod", sourceLod);
    drawFaces(fbo.id(), maps.cube.id(), 0, settings.cubeSize, toCube_);
    glGenerateTextureMipmap(maps.cube.id());
    glTextureParameteri(maps.cube.id(), GL_TEXTURE_CUBE_MAP_SEAMLESS, GL_TRUE);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

    // 2. Prefiltered specular mips: level i at prefilterLevelRoughness(i).
    maps.prefiltered = cubeTexture(settings.prefilterSize, maps.prefilterLevels);
    prefilter_.use();
    prefilter_.set("uEnvCube", 0);
    glBindTextureUnit(0, maps.cube.id());
    prefilter_.set("uSourceSize", static_cast<float>(settings.cubeSize));
    prefilter_.set("uSourceMaxLod", static_cast<float>(cubeLevels - 1));
    for (int level = 0; level < maps.prefilterLevels; ++level) {
        float roughness = prefilterLevelRoughness(level, maps.prefilterLevels);
        prefilter_.set("uPerceptualRoughness", roughness);
        // Lobes at least as wide as roughness prefilterExactRoughness are summed over a 32^2 mip.
        bool exact = roughness >= settings.prefilterExactRoughness;
        int sourceLevel = 0;
        while ((settings.cubeSize >> sourceLevel) > settings.irradianceSourceSize) ++sourceLevel;
        prefilter_.set("uExactSourceSize",
                       exact ? std::max(1, settings.cubeSize >> sourceLevel) : 0);
        prefilter_.set("uExactSourceLevel", sourceLevel);
        prefilter_.set("uGridSize", settings.prefilterGridSize);
        bool tail = !exact && roughness >= settings.prefilterTailRoughness;
        prefilter_.set("uTailSourceSize", tail ? std::max(1, settings.cubeSize >> sourceLevel) : 0);
        drawFaces(fbo.id(), maps.prefiltered.id(), level,
                  std::max(1, settings.prefilterSize >> level), prefilter_);
    }

    // 3. Irradiance / pi.
    maps.irradiance = cubeTexture(settings.irradianceSize, 1);
    irradiance_.use();
    irradiance_.set("uEnvCube", 0);
    // The mip whose face is irradianceSourceSize (or the base level of a smaller cube).
    int sourceLevel = 0;
    while ((settings.cubeSize >> sourceLevel) > settings.irradianceSourceSize) ++sourceLevel;
    irradiance_.set("uSourceLevel", sourceLevel);
    irradiance_.set("uSourceSize", std::max(1, settings.cubeSize >> sourceLevel));
    drawFaces(fbo.id(), maps.irradiance.id(), 0, settings.irradianceSize, irradiance_);

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    return maps;
}

}  // namespace pbr::ibl
