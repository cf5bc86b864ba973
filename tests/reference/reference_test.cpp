// The rasterizer against the path tracer (the claim pbrview exists to prove): every preset under
// studio, outdoor and furnace on the canonical scene, relMAE over covered pixels against the
// committed 8192-spp references, each held to its budget in budgets.json. The whole table is
// printed (and written to BUILD/tests/reference/table.md). A second test re-traces a sample of
// the references, so that committed files cannot drift from the tracer unnoticed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/material_io.h"
#include "image/image_io.h"
#include "raster/renderer.h"
#include "reference_set.h"
#include "reference_table.h"
#include "trace/tracer.h"

namespace pbr::reference {
namespace {

const std::filesystem::path kRefs = PBR_REFERENCE_DIR "/refs";
const std::filesystem::path kBudgets = PBR_REFERENCE_DIR "/budgets.json";
const std::filesystem::path kRefinedBudgets = PBR_REFERENCE_DIR "/budgets_refined.json";

// The whole table of one frame kind against its budgets file, printed and written to `tableName`
// in the build folder.
void checkTable(const std::filesystem::path& budgetsPath, int refinePasses, const char* what,
                const char* tableName) {
    const Budgets budgets = loadBudgets(budgetsPath);
    const std::vector<TableRow> rows = measureTable(kRefs, 4, refinePasses);
    const std::string table = formatTable(rows, budgets, loadNoise(kRefs));
    std::printf("relMAE of the %s against the path tracer (covered pixels, 128x128):\n%s", what,
                table.c_str());
    std::ofstream(std::filesystem::path(PBR_REFERENCE_BINARY_DIR) / tableName) << table;
    const auto& envs = referenceEnvironments();
    for (const TableRow& row : rows) {
        auto preset = budgets.find(row.preset);
        ASSERT_NE(preset, budgets.end()) << row.preset << " has no budget in " << budgetsPath;
        for (size_t e = 0; e < envs.size(); ++e)
            EXPECT_LE(row.relMae[e], preset->second.at(envs[e]).relMae)
                << row.preset << " under " << envs[e] << ": " << preset->second.at(envs[e]).note;
    }
    // Every preset on disk is in the table (a new preset needs a reference and a budget).
    EXPECT_EQ(rows.size(), materialPresetNames().size());
}

// The live frame: the split sum, as the GUI draws while the view changes.
TEST(RasterVsReference, EveryPresetWithinItsBudget) {
    checkTable(kBudgets, 0, "rasterizer's live frame", "table.md");
}

// The refined frame: raster::kRefinePasses passes of the sampled specular and clearcoat lobes,
// as the GUI shows once the view stands still (`pbrview render --refine`).
TEST(RasterVsReference, RefinedEveryPresetWithinItsBudget) {
    checkTable(kRefinedBudgets, raster::kRefinePasses, "rasterizer's refined frame",
               "table_refined.md");
}

// Mean radiance over the covered pixels: a bias (a changed tracer) moves it even where noise
// hides in relMAE.
double coveredMean(const Image& image, const Image& mask) {
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        if (mask.pixels[i].w < 0.5f) continue;
        sum += double(image.pixels[i].x) + double(image.pixels[i].y) + double(image.pixels[i].z);
        ++n;
    }
    return sum / double(n);
}

struct Sample {
    const char* preset;
    const char* env;
    double relMaeBound;  // relMAE of a fresh 128-spp trace against the reference
    double meanBound;    // |mean ratio - 1| over covered pixels
};

TEST(ReferenceFiles, SampleAgreesWithAFreshTrace) {
    // Low-noise configurations, so that 128 spp (about a second each) already tells. Measured
    // against the 8192-spp references (seed 77, 2026-12-13): matte_white/furnace relMAE 0.0125,
    // mean ratio 1.0002; chrome/studio relMAE 0.0073, mean ratio 0.9989. Bounds 1.5x the measured
    // relMAE (the fresh trace's own noise dominates it); the mean bounds 1.5x the measured
    // offset, and no tighter than 0.001 (6 sigma of a 10767-pixel mean of 1.7 % per-pixel noise).
    const Sample samples[] = {
        {"matte_white", "furnace", 0.019, 0.001},
        {"chrome", "studio", 0.011, 0.0017},
    };
    for (const Sample& s : samples) {
        Scene scene = canonicalScene(s.preset, s.env);
        trace::TraceOptions options;
        options.spp = 128;
        options.seed = 77;  // not a seed the references used
        Image fresh = trace::renderTrace(scene, options);
        Image reference = loadImage(referencePath(kRefs, s.preset, s.env));
        double relMae = coveredRelMae(fresh, reference);
        double meanRatio = coveredMean(fresh, reference) / coveredMean(reference, reference);
        std::printf("%s/%s: fresh 128 spp vs reference relMAE %.5f, mean ratio %.5f\n", s.preset,
                    s.env, relMae, meanRatio);
        EXPECT_LT(relMae, s.relMaeBound) << s.preset << "/" << s.env;
        EXPECT_LT(std::abs(meanRatio - 1.0), s.meanBound) << s.preset << "/" << s.env;
    }
}

}  // namespace
}  // namespace pbr::reference
