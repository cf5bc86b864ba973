// reference_set.h — the raster-against-reference set: every preset in assets/materials/ under the
// studio, outdoor and furnace environments, on the canonical scene (sphere, camera 0,0,4.2, fov
// 30, 128x128), with path-traced references in tests/reference/refs/<preset>_<env>.exr and
// per-preset relMAE budgets in tests/reference/budgets.json.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/scene.h"
#include "image/image.h"

namespace pbr::reference {

// studio, outdoor, furnace (the three: a studio, an outdoor one, the furnace).
const std::vector<std::string>& referenceEnvironments();

// The canonical scene for `preset` under `environment`.
Scene canonicalScene(const std::string& preset, const std::string& environment);

std::filesystem::path referencePath(const std::filesystem::path& dir, const std::string& preset,
                                    const std::string& environment);

// Samples per pixel of the committed references, and their seed.
// 2048: the studio and outdoor maps have small, very bright lights, and on this 2-core machine
// (shared) 36 references at 2048 spp take about half an hour; refs/noise.json gives each
// reference's own measured noise (relMAE against the truth it estimates), to read next to the
// table's numbers.
constexpr int kReferenceSpp = 2048;
constexpr uint64_t kReferenceSeed = 1;

struct Budget {
    double relMae = 0.0;
    std::string note;  // why, where it misses the target
};
// budgets[preset][environment]; throws pbr::Error naming the file for a malformed one or a
// preset/environment without a budget.
using Budgets = std::map<std::string, std::map<std::string, Budget>>;
Budgets loadBudgets(const std::filesystem::path& path);

// relMAE = sum |t - r| / sum |r| over r, g, b of the pixels the reference covers (alpha >= 0.5),
// exactly `pbrview diff --metric relmae`'s number.
double coveredRelMae(const Image& test, const Image& reference);

}  // namespace pbr::reference
