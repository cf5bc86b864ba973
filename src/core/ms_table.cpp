#include "core/ms_table.h"

namespace pbr {

MsTable buildMsTable(int samplesPerTexel) {
    using namespace shading;
    const int n = MS_TABLE_SIZE;
    MsTable table;
    table.texels.resize(static_cast<size_t>(n * n));
    for (int iy = 0; iy < n; ++iy) {
        float roughness = msTableCoordinate(iy);
        float alpha = glm::max(roughness * roughness, GGX_ALPHA_MIN);
        // E_avg = 2 integral_0^1 E(mu) mu dmu by the midpoint rule on the texel centres, the same
        // points the lookup interpolates between.
        float eavg = 0.0f;
        for (int ix = 0; ix < n; ++ix) {
            float mu = msTableCoordinate(ix);
            float e = ggxSingleScatterAlbedo(mu, alpha, samplesPerTexel);
            table.texels[static_cast<size_t>(iy * n + ix)].x = e;
            eavg += 2.0f * e * mu / static_cast<float>(n);
        }
        for (int ix = 0; ix < n; ++ix) table.texels[static_cast<size_t>(iy * n + ix)].y = eavg;
    }
    return table;
}

const MsTable& msTable() {
    static const MsTable table = buildMsTable(kMsTableSamples);
    return table;
}

namespace shading {
vec2 msTableTexel(int ix, int iy) {
    return msTable().texels[static_cast<size_t>(iy * MS_TABLE_SIZE + ix)];
}
}  // namespace shading

}  // namespace pbr
