// The split-sum lookup tables: the GPU pass (lut.frag) against the CPU reference compiled from the
// same shared integrands (lut_cpu.cpp), and the shipped resolution against a converged table.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "gl/context.h"
#include "ibl/luts.h"
#include "ibl/ms_texture.h"
#include "ibl/readback.h"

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

}  // namespace
}  // namespace pbr::test
