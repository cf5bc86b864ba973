// The split-sum lookup tables: the GPU pass (lut.frag) against the CPU reference compiled from the
// same shared integrands (lut_cpu.cpp), and the shipped resolution against a converged table.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/shading.h"
#include "gl/context.h"
#include "ibl/luts.h"
#include "ibl/ms_texture.h"
#include "ibl/readback.h"

namespace pbr::shading {
#include "ibl/lut_integrands.glsl"
}  // namespace pbr::shading

namespace pbr::test {
namespace {

TEST(Luts, GpuMatchesCpu) {
    auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
    gl::Texture ms = ibl::uploadMsTable();
    ibl::LutSettings settings;
    ibl::GpuLuts gpu = ibl::computeLutsGpu(settings, ms.id());
    ibl::CpuLuts cpu = ibl::computeLutsCpu(settings);
    Image dfg = ibl::readTexture2D(gpu.dfg.id(), 0);
    Image coat = ibl::readTexture2D(gpu.coat.id(), 0);
    ASSERT_EQ(dfg.width, settings.size);
    float worstDfg = 0.0f, worstCoat = 0.0f;
    for (size_t k = 0; k < cpu.dfg.size(); ++k)
        for (int c = 0; c < 4; ++c) {
            worstDfg = std::max(worstDfg, std::abs(dfg.pixels[k][c] - cpu.dfg[k][c]));
            worstCoat = std::max(worstCoat, std::abs(coat.pixels[k][c] - cpu.coat[k][c]));
        }
    std::printf("max |GPU - CPU|: DFG/diffuse table %.3g, sheen/clearcoat table %.3g\n",
                static_cast<double>(worstDfg), static_cast<double>(worstCoat));
    // DFG scale, bias and the diffuse albedos: measured 2.4e-7 on llvmpipe (float rounding of
    // the same code); 1e-6 is 4x that and far below what a change of
    // formula, sample set or layout does (the 256- vs 4096-sample difference alone is 4.2e-3).
    EXPECT_LT(worstDfg, 1e-6f);
    // Clearcoat albedo: measured 5.3e-4, only in the rows with clearcoatGloss >= 0.97, where GTR1's
    // alpha is ~1e-3 and each f / pdf term is a ratio of two ~1e5 numbers whose float rounding
    // (FMA contraction on the GPU) differs; every other texel agrees to 1e-5. 2e-3 is 5% of the
    // coat's F0 (0.04), the smallest albedo it has.
    EXPECT_LT(worstCoat, 2e-3f);
}

// The tables the renderer uploads (computed at build time by lut_generator) are the CPU
// reference's at the default settings, digit for digit (%.9e round-trips a float), and the GPU
// upload holds them unchanged; GpuMatchesCpu above ties them to the GPU pass.
TEST(Luts, BuiltinTablesAreTheCpuReference) {
    ibl::LutSettings settings;
    const ibl::CpuLuts& builtin = ibl::builtinLuts();
    ibl::CpuLuts cpu = ibl::computeLutsCpu(settings);
    ASSERT_EQ(builtin.size, cpu.size);
    ASSERT_EQ(builtin.dfg.size(), cpu.dfg.size());
    ASSERT_EQ(builtin.coat.size(), cpu.coat.size());
    for (size_t k = 0; k < cpu.dfg.size(); ++k) {
        ASSERT_EQ(builtin.dfg[k], cpu.dfg[k]) << "dfg texel " << k;
        ASSERT_EQ(builtin.coat[k], cpu.coat[k]) << "coat texel " << k;
    }
    auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
    gl::Texture ms = ibl::uploadMsTable();
    ibl::GpuLuts gpu = ibl::makeLuts(settings, ms.id());
    Image dfg = ibl::readTexture2D(gpu.dfg.id(), 0);
    Image coat = ibl::readTexture2D(gpu.coat.id(), 0);
    ASSERT_EQ(dfg.width, settings.size);
    for (size_t k = 0; k < cpu.dfg.size(); ++k) {
        ASSERT_EQ(dfg.pixels[k], cpu.dfg[k]) << "uploaded dfg texel " << k;
        ASSERT_EQ(coat.pixels[k], cpu.coat[k]) << "uploaded coat texel " << k;
    }
}

// The shipped 32 x 32 x 256 table against a 32 x 32 x 4096 one at the same texels: the sample
// count's error.
TEST(Luts, ShippedSampleCountIsConverged) {
    ibl::LutSettings shipped;
    ibl::LutSettings converged;
    converged.samples = 4096;
    ibl::CpuLuts a = ibl::computeLutsCpu(shipped), b = ibl::computeLutsCpu(converged);
    float worst = 0.0f;
    for (size_t k = 0; k < a.dfg.size(); ++k)
        worst = std::max(worst, std::abs((a.dfg[k].x + a.dfg[k].y) - (b.dfg[k].x + b.dfg[k].y)));
    std::printf("max |E(256) - E(4096)| of scale + bias: %.3g\n", static_cast<double>(worst));
    // Measured 4.2e-3; 5e-3 is a sixth of the accuracy
    // budget against the tracer (0.03).
    EXPECT_LT(worst, 5e-3f);
}

// The coat LUT's Fw-weighted albedos give what a clearcoat leaves of the base lobes as
// ibl_shading.glsl combines them, against a 65536-point estimate of the shared BSDF's own
// integral of (1 - clearcoat F_coat(LoH)) f cos (bsdf.glsl's layering), at texel centres so that
// only the table's sample count differs.
TEST(Luts, CoatAttenuationMatchesTheSharedBsdf) {
    using namespace shading;
    const ibl::CpuLuts& luts = ibl::builtinLuts();
    const int n = luts.size, samples = 65536;
    const float clearcoat = 1.0f, keep = 1.0f - clearcoat * CLEARCOAT_F0,
                lose = clearcoat * (1.0f - CLEARCOAT_F0);
    float worstSpecular = 0.0f, worstDiffuse = 0.0f;
    for (int j : {6, 13, 20, 28}) {
        for (int i : {1, 5, 12, 24, 31}) {
            float NoV = lutNoV(i, n), roughness = lutRoughness(j, n);
            float alpha = std::max(roughness * roughness, GGX_ALPHA_MIN);
            glm::vec4 dfg = luts.dfg[static_cast<size_t>(j * n + i)];
            glm::vec4 coat = luts.coat[static_cast<size_t>(j * n + i)];
            vec3 wo = lutViewDirection(NoV);
            const float f0 = 0.3f;
            double specular = 0.0, diffuse = 0.0;
            for (int k = 0; k < samples; ++k) {
                vec2 u = hammersley(uint(k), uint(samples));
                vec3 wi = reflect(-wo, sampleGgxVndf(wo, u, alpha, alpha));
                if (wi.z > 0.0f) {
                    float LoH = halfAngleCosine(wo, wi);
                    float f = evalSpecularGGX(wo, wi, normalize(wo + wi), vec3(f0), alpha, alpha).x;
                    specular +=
                        static_cast<double>((1.0f - clearcoat * F_Schlick(CLEARCOAT_F0, LoH)) * f *
                                            wi.z / pdfSpecularVndf(wo, wi, alpha, alpha));
                }
                vec3 wd = sampleCosineHemisphere(u);
                if (wd.z <= BSDF_COS_EPSILON) continue;
                float LoH = saturate(dot(wd, normalize(wo + wd)));
                diffuse += static_cast<double>((1.0f - clearcoat * F_Schlick(CLEARCOAT_F0, LoH)) *
                                               Fd_Burley(NoV, wd.z, LoH, roughness) * PI);
            }
            float specularLut =
                keep * (f0 * dfg.x + dfg.y) - lose * (f0 * (dfg.y - coat.z) + coat.z);
            float diffuseLut = keep * dfg.z - lose * coat.w;
            worstSpecular = std::max(
                worstSpecular, std::abs(specularLut - static_cast<float>(specular / samples)));
            worstDiffuse = std::max(worstDiffuse,
                                    std::abs(diffuseLut - static_cast<float>(diffuse / samples)));
        }
    }
    std::printf("max |LUT - estimate| of the coated GGX / Burley albedo: %.3g / %.3g\n",
                static_cast<double>(worstSpecular), static_cast<double>(worstDiffuse));
    // Measured 1.1e-3 / 1.0e-3 (the table's 256 points against 65536); 3e-3 is under the 256-point
    // DFG error (4.2e-3, ShippedSampleCountIsConverged). The view's 1 - F_coat(NoV) that the
    // table replaced is 0.21 / 1.02 off here (grazing texels).
    EXPECT_LT(worstSpecular, 3e-3f);
    EXPECT_LT(worstDiffuse, 3e-3f);
}

}  // namespace
}  // namespace pbr::test
