// The CPU reference of the split-sum tables: the very same integrands as lut.frag, compiled as
// C++ inside namespace pbr::shading (where the shared BSDF lives).
#include "core/shading.h"

namespace pbr::shading {
#include "ibl/lut_integrands.glsl"
}  // namespace pbr::shading

#include "ibl/luts.h"

namespace pbr::ibl {

CpuLuts computeLutsCpu(const LutSettings& settings) {
    CpuLuts luts;
    const int n = settings.size;
    luts.size = n;
    luts.dfg.resize(static_cast<size_t>(n * n));
    luts.coat.resize(static_cast<size_t>(n * n));
    for (int j = 0; j < n; ++j) {
        float y = shading::lutRoughness(j, n);
        for (int i = 0; i < n; ++i) {
            float x = shading::lutNoV(i, n);
            glm::vec2 dfg = shading::integrateDfg(x, y, settings.samples);
            glm::vec3 diffuse = shading::integrateDiffuseAlbedos(x, y, settings.samples);
            size_t k = static_cast<size_t>(j * n + i);
            luts.dfg[k] = glm::vec4(dfg, diffuse.x, diffuse.y);
            luts.coat[k] =
                glm::vec4(diffuse.z, shading::integrateClearcoatAlbedo(x, y, settings.samples),
                          shading::integrateCoatAttenuation(x, y, settings.samples));
        }
    }
    return luts;
}

}  // namespace pbr::ibl
