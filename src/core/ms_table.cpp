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
        float eavg = 0.0f;
        for (int ix = 0; ix < n; ++ix) {
            float mu = msTableMu(ix);
            float e = ggxSingleScatterAlbedo(mu, alpha, samplesPerTexel);
            table.texels[static_cast<size_t>(iy * n + ix)].x = e;
            eavg += 2.0f * e * mu / static_cast<float>(n);
        }
        for (int ix = 0; ix < n; ++ix) table.texels[static_cast<size_t>(iy * n + ix)].y = eavg;
    }
    return table;
}

namespace {
#ifdef PBR_MS_TABLE_GENERATOR
// The generator itself has no table yet; it never evaluates the compensated BSDF.
const glm::vec2 kMsTableData[1] = {{0.0f, 0.0f}};
#else
const glm::vec2 kMsTableData[] = {
#include "ms_table_data.inc"
};
static_assert(sizeof(kMsTableData) / sizeof(kMsTableData[0]) ==
              shading::MS_TABLE_SIZE * shading::MS_TABLE_SIZE);
#endif
}  // namespace

const MsTable& msTable() {
    static const MsTable table{std::vector<glm::vec2>(std::begin(kMsTableData), std::end(kMsTableData))};
    return table;
}

namespace shading {
vec2 msTableTexel(int ix, int iy) { return kMsTableData[iy * MS_TABLE_SIZE + ix]; }
}  // namespace shading

}  // namespace pbr
