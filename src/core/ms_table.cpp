#include "core/ms_table.h"

namespace pbr {

MsTable buildMsTable(int samplesPerTexel) {
    using namespace shading;
    const int n = MS_TABLE_SIZE;
    MsTable table;
    table.texels.resize(static_cast<size_t>(n * n));
    for (int iy = 0; iy < n; ++iy) {
        float roughness = msTableRoughness(iy);
        float alpha = glm::max(roughness * roughness, GGX_ALPHA_MIN);
        // E_avg = 2 integral_0^1 E(mu) mu dmu by the midpoint rule on the texel centres, the same
        // points the lookup interpolates between.
        // Both stored as losses (energy.glsl): 1 - e is exact in float for e in [0.5, 1]
        // (Sterbenz), and 1 - E_avg = 2 integral (1 - E) mu dmu since 2 integral mu dmu = 1.
        float eavgLoss = 0.0f;
        for (int ix = 0; ix < n; ++ix) {
            float mu = msTableMu(ix);
            float loss = 1.0f - ggxSingleScatterAlbedo(mu, alpha, samplesPerTexel);
            table.texels[static_cast<size_t>(iy * n + ix)].x = loss;
            eavgLoss += 2.0f * loss * mu / static_cast<float>(n);
        }
        for (int ix = 0; ix < n; ++ix) table.texels[static_cast<size_t>(iy * n + ix)].y = eavgLoss;
    }
    return table;
}

// The array behind shading::msTableTexel (inline in core/shading.h, so that lookups inline).
namespace shading {
#ifdef PBR_MS_TABLE_GENERATOR
// The generator itself has no table yet; it never evaluates the compensated BSDF.
// (External linkage: core/shading.h declares it extern before this definition.)
const vec2 msTableData[1] = {{0.0f, 0.0f}};
#else
const vec2 msTableData[] = {
#include "ms_table_data.inc"
};
static_assert(sizeof(msTableData) / sizeof(msTableData[0]) == MS_TABLE_SIZE * MS_TABLE_SIZE);
#endif
}  // namespace shading

const MsTable& msTable() {
    static const MsTable table{
        std::vector<glm::vec2>(std::begin(shading::msTableData), std::end(shading::msTableData))};
    return table;
}

}  // namespace pbr
