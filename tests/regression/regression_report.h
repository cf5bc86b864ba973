// regression_report.h — what a failing regression check leaves behind: <report>/<name>/ with
// actual.png, expected.png, heatmap.png and result.json, and one <report>/index.html covering
// every scene that currently fails (side by side, metrics, links).
#pragma once

#include <filesystem>
#include <string>

#include "diff/diff_metrics.h"
#include "image/image.h"

namespace pbr::regression {

struct CheckResult {
    std::string name;
    double flipTolerance = 0.0;
    diff::DiffReport report;
};

// Writes the scene's folder (the actual PNG is copied from `actualPng`, the golden from
// `goldenPng`) and rebuilds index.html; returns the index's path.
std::filesystem::path writeFailure(const std::filesystem::path& reportDir,
                                   const CheckResult& result,
                                   const std::filesystem::path& actualPng,
                                   const std::filesystem::path& goldenPng);

// A scene that passes removes its stale folder and rebuilds index.html (gone when none fails).
void clearFailure(const std::filesystem::path& reportDir, const std::string& name);

}  // namespace pbr::regression
