// diff_report.h — how `pbrview diff` prints a DiffReport: a short human-readable summary, or one
// JSON object with every metric (--json).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "diff/diff_metrics.h"

namespace pbr::diff {

// "pass", "warn", "fail", "size_mismatch", "unreadable" for the ExitStatus values.
const char* statusName(int status);

// Keys: status, exit_code, metric, deciding_metric, width, height, mask, covered_pixels,
// nonfinite_pixels, rmse, psnr_db, relmae, max_error {value, x, y}, flip {mode, mean, max, ppd,
// exposures {start, stop, count} (HDR only)}, percent_over_fail, thresholds {fail, warn,
// fail_percent}. Infinite values (PSNR of identical images, relMAE against a black reference) and
// NaN are written as null.
nlohmann::json reportJson(const DiffReport& report, const DiffSettings& settings);

std::string reportText(const DiffReport& report, const DiffSettings& settings);

}  // namespace pbr::diff
