#include "ibl/environment_maps.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/shading.h"

namespace pbr::ibl {

int mipCount(int size) {
    int levels = 1;
    while ((size >>= 1) > 0) ++levels;
    return levels;
}

namespace {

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

// Draws the full-screen triangle into every face of `cube` at `level` with `program` in use, one
// draw per face (faces of 256^2 span 16 of llvmpipe's 64x64 tiles, enough for both threads).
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

// llvmpipe bins a draw into 64x64-pixel tiles and gives each of its threads whole tiles, and it
// cannot overlap draws into different faces (each new attachment ends the scene): one draw per
// face of <= 64^2 is one tile, so those levels ran on one of the two threads (bench raster
// measured wall == CPU time). The face atlas holds all six faces of a level for ONE draw
// (face_atlas.glsl): three faces in each of two tiles below 64^2, the faces side by side from
// there up (one or more tiles each), so that both threads get an equal share. Each face stays a
// rectangle whose origin is a multiple of its (power-of-two) size, so llvmpipe's 4x4-pixel
// blocks shade the same texels together as a draw into the face does (the same lanes leave the
// texel-run loops together), and one glCopyImageSubData per face moves it into the cube: a raw
// copy of the RGBA16F texels, so the maps are bit-identical to drawing into the faces.
constexpr int kRasterTile = 64;  // llvmpipe's TILE_SIZE

struct FaceAtlas {
    int width = 0, height = 0;
    GLint origins[12] = {};  // face f's lower-left texel: (origins[2f], origins[2f + 1])
};

FaceAtlas faceAtlas(int size) {
    FaceAtlas atlas;
    int facesPerRow = std::max(1, kRasterTile / size);  // across one tile
    int facesPerTile = facesPerRow * facesPerRow >= 3 ? 3 : 1;
    int tileSpan = std::max(size, kRasterTile);
    for (int face = 0; face < 6; ++face) {
        int slot = face % facesPerTile;
        int x = face / facesPerTile * tileSpan + slot % facesPerRow * size;
        int y = slot / facesPerRow * size;
        atlas.origins[2 * face] = x;
        atlas.origins[2 * face + 1] = y;
        atlas.width = std::max(atlas.width, x + size);
        atlas.height = std::max(atlas.height, y + size);
    }
    return atlas;
}

// drawFaces through the face atlas, for programs that include face_atlas.glsl: output i of the
// program goes to level `level` of cubes[i] (all of face `size`).
void drawFaceAtlas(GLuint fbo, std::initializer_list<GLuint> cubes, int level, int size,
                   const gl::Program& program) {
    FaceAtlas layout = faceAtlas(size);
    std::vector<gl::Texture> atlases;
    std::vector<GLenum> buffers;
    for (size_t i = 0; i < cubes.size(); ++i) {
        atlases.push_back(gl::createTexture(GL_TEXTURE_2D));
        // The cube's format, so that the copy is the texels a draw into the face would have
        // written.
        glTextureStorage2D(atlases.back().id(), 1, GL_RGBA16F, layout.width, layout.height);
        GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
        glNamedFramebufferTexture(fbo, attachment, atlases.back().id(), 0);
        buffers.push_back(attachment);
    }
    glNamedFramebufferDrawBuffers(fbo, static_cast<GLsizei>(buffers.size()), buffers.data());
    gl::checkFramebuffer("an environment face atlas");
    glViewport(0, 0, layout.width, layout.height);
    program.set("uSize", static_cast<float>(size));
    glUniform2iv(program.location("uFaceOrigin"), 6, layout.origins);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    size_t i = 0;
    for (GLuint cube : cubes) {
        for (int face = 0; face < 6; ++face)
            glCopyImageSubData(atlases[i].id(), GL_TEXTURE_2D, 0, layout.origins[2 * face],
                               layout.origins[2 * face + 1], 0, cube, GL_TEXTURE_CUBE_MAP, level, 0,
                               0, face, size, size, 1);
        ++i;
    }
    // Back to one target for the next pass.
    for (size_t k = 1; k < cubes.size(); ++k)
        glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(k), 0, 0);
    const GLenum first = GL_COLOR_ATTACHMENT0;
    glNamedFramebufferDrawBuffers(fbo, 1, &first);
}
void drawFaceAtlas(GLuint fbo, GLuint cube, int level, int size, const gl::Program& program) {
    drawFaceAtlas(fbo, {cube}, level, size, program);
}

// One cube mip as texel_table.frag's n x 6n table (RGBA32F: the radiance is an exact copy of the
// half-float texels, and the solid angles need the precision).
struct TexelTable {
    gl::Texture radiance, centroids;
    gl::Buffer blocks;  // texel_table.glsl's three uniform blocks
    int size = 0;
};

// texel_table.glsl's block layout: faces 2b, 2b + 1 per block.
constexpr int kTableBlockEntries = 2048;
constexpr GLsizeiptr kTableBlockBytes = kTableBlockEntries * 16;

gl::Texture tableTexture(int width, int height) {
    gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(texture.id(), 1, GL_RGBA32F, width, height);
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return texture;
}

// Throws unless a table of face `size` fits its layout (`fits`) and this driver's blocks.
void checkTableFits(bool fits, GLsizeiptr blockBytes, int size) {
    GLint maxBlockBytes = 0;
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &maxBlockBytes);
    if (!fits || maxBlockBytes < blockBytes)
        throw Error("IBL: a " + std::to_string(size) +
                        "^2 texel table does not fit this driver's uniform blocks (" +
                        std::to_string(maxBlockBytes) + " bytes)",
                    1);
}

// texel_table.frag's tables of cube mip `level` (face `size`); childSums: the coarse table
// (coarse_table.glsl) of the texel table one mip finer.
TexelTable drawTexelTable(const gl::Program& program, GLuint cube, int level, int size,
                          bool childSums) {
    TexelTable table;
    table.size = size;
    table.radiance = tableTexture(size, 6 * size);
    table.centroids = tableTexture(size, 6 * size);
    gl::Framebuffer fbo = gl::createFramebuffer();
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, table.radiance.id(), 0);
    glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT1, table.centroids.id(), 0);
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glNamedFramebufferDrawBuffers(fbo.id(), 2, buffers);
    GLint previous = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    gl::checkFramebuffer("an environment texel table");
    glViewport(0, 0, size, 6 * size);
    program.use();
    program.set("uEnvCube", 0);
    program.set("uSourceLevel", level);
    program.set("uSourceSize", size);
    program.set("uChildSums", childSums ? 1 : 0);
    glBindTextureUnit(0, cube);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
    return table;
}

TexelTable makeTexelTable(const gl::Program& program, GLuint cube, int level, int size) {
    checkTableFits(2 * size * size <= kTableBlockEntries, kTableBlockBytes, size);
    TexelTable table = drawTexelTable(program, cube, level, size, false);
    // Copied on the GPU side into the uniform blocks, two faces per block.
    table.blocks = gl::createBuffer();
    glNamedBufferStorage(table.blocks.id(), 3 * kTableBlockBytes, nullptr, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, table.blocks.id());
    const GLsizei bytes = 2 * size * size * 16;
    for (int b = 0; b < 3; ++b) {
        GLintptr offset = b * kTableBlockBytes;
        glGetTextureSubImage(table.radiance.id(), 0, 0, 2 * b * size, 0, size, 2 * size, 1, GL_RGBA,
                             GL_FLOAT, bytes, reinterpret_cast<void*>(offset));
    }
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    return table;
}

// coarse_table.glsl's one block: the 16^2 coarse table's radiance, then its centroids.
constexpr int kCoarseSize = 16;
constexpr GLsizeiptr kCoarseBlockBytes = 2 * 6 * kCoarseSize * kCoarseSize * 16;

// The coarse table of a 2 kCoarseSize texel table: mip `level` of `cube` (face kCoarseSize)
// has it as children.
TexelTable makeCoarseTable(const gl::Program& program, GLuint cube, int level) {
    checkTableFits(true, kCoarseBlockBytes, kCoarseSize);
    TexelTable table = drawTexelTable(program, cube, level, kCoarseSize, true);
    table.blocks = gl::createBuffer();
    glNamedBufferStorage(table.blocks.id(), kCoarseBlockBytes, nullptr, 0);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, table.blocks.id());
    const GLsizei bytes = static_cast<GLsizei>(kCoarseBlockBytes / 2);
    glGetTextureSubImage(table.radiance.id(), 0, 0, 0, 0, kCoarseSize, 6 * kCoarseSize, 1, GL_RGBA,
                         GL_FLOAT, bytes, nullptr);
    glGetTextureSubImage(table.centroids.id(), 0, 0, 0, 0, kCoarseSize, 6 * kCoarseSize, 1, GL_RGBA,
                         GL_FLOAT, bytes, reinterpret_cast<void*>(kCoarseBlockBytes / 2));
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    return table;
}

// Binds `table` for a program that includes texel_table.glsl (blocks 0 to 2).
void useTexelTable(const gl::Program& program, const TexelTable& table) {
    program.set("uTableSize", table.size);
    for (GLuint b = 0; b < 3; ++b)
        glBindBufferRange(GL_UNIFORM_BUFFER, b, table.blocks.id(),
                          static_cast<GLintptr>(b) * kTableBlockBytes, kTableBlockBytes);
}

// The mip of a cube of face `cubeSize` whose face is `size` (or the base level of a smaller cube).
int mipOfSize(int cubeSize, int size) {
    int level = 0;
    while ((cubeSize >> level) > size) ++level;
    return level;
}

// The narrow levels whose uniform grid is finer than a base texel (every point reads lod 0:
// level 1, roughness 0.04) take prefilter.frag's warped grid instead: kWarpedGridSize^2 points,
// spacing c = kGridWarp of the uniform one at the lobe's core and 2 - c at the window's edge.
// Against 96^2 uniform points, 20^2 warped ones (c = 0.4) were closer than 24^2 uniform ones on
// every face of level 1 (relMAE 0.0001-0.0005 against 0.0001-0.0011, studio and outdoor) and
// the reference table did not move. Level 2 keeps its uniform, mip-matched grid: warped, it
// was closer to the brute force too, but copper studio's table cell rose 0.006 (gold fell 0.011).
constexpr int kWarpedGridSize = 20;
constexpr float kGridWarp = 0.4f;

// Ends a pass for BakeTimings: waits for the GPU and returns the time since the previous pass.
class PassClock {
  public:
    explicit PassClock(bool enabled) : enabled_(enabled) { lap(); }
    StageTime lap() {
        if (!enabled_) return {};
        glFinish();
        return clock_.lap();
    }

  private:
    bool enabled_;
    LapClock clock_;
};

}  // namespace

float prefilterLevelRoughness(int level, int levels) {
    if (levels < 2) return 0.0f;
    float t = static_cast<float>(level) / static_cast<float>(levels - 1);
    return t * t;
}

namespace {
const char* const kFullscreen = "ibl/fullscreen.vert";
const char* const kToCube = "ibl/equirect_to_cube.frag";
const char* const kPrefilter = "ibl/prefilter.frag";
const char* const kIrradiance = "ibl/irradiance.frag";
const char* const kTexelTable = "ibl/texel_table.frag";
}  // namespace

IblBaker::IblBaker()
    : toCube_({{GL_VERTEX_SHADER, kFullscreen}, {GL_FRAGMENT_SHADER, kToCube}}),
      prefilter_({{GL_VERTEX_SHADER, kFullscreen}, {GL_FRAGMENT_SHADER, kPrefilter}}),
      irradiance_({{GL_VERTEX_SHADER, kFullscreen}, {GL_FRAGMENT_SHADER, kIrradiance}}),
      texelTable_({{GL_VERTEX_SHADER, kFullscreen}, {GL_FRAGMENT_SHADER, kTexelTable}}) {}

std::vector<std::filesystem::path> IblBaker::shaderFiles() {
    return {kFullscreen, kToCube, kPrefilter, kIrradiance, kTexelTable};
}

void allocateEnvironmentTextures(EnvironmentMaps& maps) {
    // Equirect: image row 0 (the top, v = 0 at +Y) is texture row 0, so texture t = v.
    maps.equirect = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(maps.equirect.id(), mipCount(std::max(maps.width, maps.height)), GL_RGBA32F,
                       maps.width, maps.height);
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(maps.equirect.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    maps.prefiltered = cubeTexture(maps.prefilterSize, maps.prefilterLevels);
    maps.irradiance = cubeTexture(maps.irradianceSize, 1);
    for (gl::Texture& moment : maps.diffuseMoments) moment = cubeTexture(maps.irradianceSize, 1);
}

EnvironmentMaps bakeLayout(int width, int height, const IblSettings& settings) {
    EnvironmentMaps maps;
    maps.width = width;
    maps.height = height;
    maps.cubeSize = settings.cubeSize;
    maps.prefilterSize = settings.prefilterSize;
    maps.prefilterLevels = std::min(settings.prefilterLevels, mipCount(settings.prefilterSize));
    maps.irradianceSize = settings.irradianceSize;
    return maps;
}

EnvironmentMaps IblBaker::bake(const Image& equirect, const IblSettings& settings,
                               BakeTimings* timings) const {
    if (equirect.width < 2 || equirect.height < 1 ||
        equirect.pixels.size() != static_cast<size_t>(equirect.width) * equirect.height)
        throw Error("environment image is empty or malformed");
    EnvironmentMaps maps = bakeLayout(equirect.width, equirect.height, settings);
    BakeTimings unused;
    BakeTimings& times = timings ? *timings : unused;
    times.prefilter.clear();
    PassClock clock(timings != nullptr);

    allocateEnvironmentTextures(maps);
    glTextureSubImage2D(maps.equirect.id(), 0, 0, 0, equirect.width, equirect.height, GL_RGBA,
                        GL_FLOAT, equirect.pixels.data());
    glGenerateTextureMipmap(maps.equirect.id());

    times.upload = clock.lap();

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
    times.cube = clock.lap();

    // 2. Prefiltered specular mips: level i at prefilterLevelRoughness(i). The exact sums and
    // the tails run over the table of the irradianceSourceSize mip.
    std::map<int, TexelTable> tables;  // by face size, made on first use
    auto tableOfSize = [&](int size) -> const TexelTable& {
        int level = mipOfSize(settings.cubeSize, size);
        int n = std::max(1, settings.cubeSize >> level);
        auto found = tables.find(n);
        if (found == tables.end())
            found = tables.emplace(n, makeTexelTable(texelTable_, maps.cube.id(), level, n)).first;
        return found->second;
    };
    std::optional<TexelTable> coarseTable;  // of the tail's texel table, made on first use
    prefilter_.use();
    prefilter_.set("uEnvCube", 0);
    glBindTextureUnit(0, maps.cube.id());
    prefilter_.set("uSourceSize", static_cast<float>(settings.cubeSize));
    prefilter_.set("uSourceMaxLod", static_cast<float>(cubeLevels - 1));
    // Narrow lobes whose grid is finer than a base texel read lod 0 (prefilter.frag clamps): a
    // sampler without mips then gives the same texels without llvmpipe's mip-selection work.
    gl::Sampler baseLevelSampler = gl::createSampler();
    glSamplerParameteri(baseLevelSampler.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(baseLevelSampler.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(baseLevelSampler.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(baseLevelSampler.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    for (int level = 0; level < maps.prefilterLevels; ++level) {
        float roughness = prefilterLevelRoughness(level, maps.prefilterLevels);
        prefilter_.set("uPerceptualRoughness", roughness);
        bool exact = roughness >= settings.prefilterExactRoughness;
        bool tail = !exact && roughness >= settings.prefilterTailRoughness;
        prefilter_.set("uExact", exact ? 1 : 0);
        if (exact || tail) {
            const TexelTable& table =
                tableOfSize(exact ? settings.exactSourceSize : settings.tailSourceSize);
            bool hierarchical = tail && settings.hierarchicalTail && table.size == 2 * kCoarseSize;
            if (hierarchical && !coarseTable)
                coarseTable = makeCoarseTable(texelTable_, maps.cube.id(),
                                              mipOfSize(settings.cubeSize, kCoarseSize));
            prefilter_.use();
            useTexelTable(prefilter_, table);
            if (hierarchical)
                glBindBufferRange(GL_UNIFORM_BUFFER, 3, coarseTable->blocks.id(), 0,
                                  kCoarseBlockBytes);
            glBindTextureUnit(0, maps.cube.id());
            prefilter_.set("uTail", !tail ? 0 : hierarchical ? 2 : 1);
        } else {
            prefilter_.set("uTail", 0);
        }
        // prefilter.frag's window and the lod of its grid's widest spacing ((2 - c) halfWidth du
        // at the window's edge, du = 2 / gridSize), to pick the grid and the sampler: when even
        // that is finer than a base texel, every point reads lod 0.
        float alpha = std::max(roughness * roughness, shading::GGX_ALPHA_MIN);
        float halfWidth = std::min(std::tan(2.0f * std::atan(8.0f * alpha)), 4.0f);
        auto widestLod = [&](int gridSize, float warp) {
            return std::log2((2.0f - warp) * halfWidth * 2.0f / static_cast<float>(gridSize) /
                             (2.0f / static_cast<float>(settings.cubeSize)));
        };
        bool warped = widestLod(settings.prefilterGridSize, 1.0f) < 0.0f;
        int gridSize = warped ? kWarpedGridSize : settings.prefilterGridSize;
        float warp = warped ? kGridWarp : 1.0f;
        prefilter_.set("uRefineWidth", halfWidth + settings.tailRefineMargin);
        prefilter_.set("uGridSize", gridSize);
        prefilter_.set("uGridWarp", warp);
        bool baseLevel = roughness > 0.0f && !exact && widestLod(gridSize, warp) < 0.0f;
        glBindSampler(0, baseLevel ? baseLevelSampler.id() : 0);
        drawFaceAtlas(fbo.id(), maps.prefiltered.id(), level,
                      std::max(1, settings.prefilterSize >> level), prefilter_);
        glBindSampler(0, 0);  // the texel tables of later levels read the mips
        times.prefilter.push_back(clock.lap());
    }

    // 3. Irradiance / pi and the diffuse moments, in one sum.
    const TexelTable& irradianceTable = tableOfSize(settings.irradianceSourceSize);
    const bool coarseIrradiance =
        settings.hierarchicalIrradiance && irradianceTable.size == 2 * kCoarseSize;
    if (coarseIrradiance && !coarseTable)
        coarseTable =
            makeCoarseTable(texelTable_, maps.cube.id(), mipOfSize(settings.cubeSize, kCoarseSize));
    irradiance_.use();
    useTexelTable(irradiance_, irradianceTable);
    irradiance_.set("uCoarseSum", coarseIrradiance ? 1 : 0);
    if (coarseIrradiance)
        glBindBufferRange(GL_UNIFORM_BUFFER, 3, coarseTable->blocks.id(), 0, kCoarseBlockBytes);
    drawFaceAtlas(fbo.id(),
                  {maps.irradiance.id(), maps.diffuseMoments[0].id(), maps.diffuseMoments[1].id()},
                  0, settings.irradianceSize, irradiance_);
    times.irradiance = clock.lap();

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
    return maps;
}

}  // namespace pbr::ibl
