// The default-resolution tables as lut_generator computed them at build time, and their upload.
#include "gl/program.h"
#include "ibl/luts.h"

namespace pbr::ibl {

namespace {

const glm::vec4 kBuiltinTexels[] = {
#include "lut_data.inc"
};
constexpr int kBuiltinSize = LutSettings{}.size;
static_assert(sizeof(kBuiltinTexels) / sizeof(kBuiltinTexels[0]) ==
              2 * kBuiltinSize * kBuiltinSize);

gl::Texture uploadTable(const std::vector<glm::vec4>& texels, int size) {
    gl::Texture texture = createLutTexture(size);
    // Row j of the table (roughness j / (size - 1)) is texel row j, as lut.frag writes it.
    glTextureSubImage2D(texture.id(), 0, 0, 0, size, size, GL_RGBA, GL_FLOAT, texels.data());
    return texture;
}

}  // namespace

const CpuLuts& builtinLuts() {
    static const CpuLuts luts = [] {
        CpuLuts t;
        const size_t count = static_cast<size_t>(kBuiltinSize * kBuiltinSize);
        t.size = kBuiltinSize;
        t.dfg.assign(std::begin(kBuiltinTexels), std::begin(kBuiltinTexels) + count);
        t.coat.assign(std::begin(kBuiltinTexels) + count, std::end(kBuiltinTexels));
        return t;
    }();
    return luts;
}

GpuLuts uploadLuts(const CpuLuts& luts) {
    GpuLuts gpu;
    gpu.size = luts.size;
    gpu.dfg = uploadTable(luts.dfg, luts.size);
    gpu.coat = uploadTable(luts.coat, luts.size);
    return gpu;
}

GpuLuts makeLuts(const LutSettings& settings, GLuint msTable) {
    const LutSettings builtin;
    if (settings.size == builtin.size && settings.samples == builtin.samples)
        return uploadLuts(builtinLuts());
    return computeLutsGpu(settings, msTable);
}

}  // namespace pbr::ibl
