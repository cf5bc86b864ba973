// diff_report.cpp — text and JSON forms of a DiffReport.
#include "diff/diff_report.h"

#include <cmath>
#include <cstdio>

namespace pbr::diff {

namespace {

nlohmann::json number(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json optionalNumber(const std::optional<double>& v) {
    return v ? number(*v) : nlohmann::json();
}

std::string format(const char* pattern, double v) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "n/a";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, v);
    return buffer;
}

}  // namespace

const char* statusName(int status) {
    switch (status) {
        case kExitPass:
            return "pass";
        case kExitWarn:
            return "warn";
        case kExitFail:
            return "fail";
        case kExitSizeMismatch:
            return "size_mismatch";
        default:
            return "unreadable";
    }
}

nlohmann::json reportJson(const DiffReport& r, const DiffSettings& s) {
    nlohmann::json flip = {{"mode", r.hdrFlip ? "hdr" : "ldr"},
                           {"mean", number(r.flipMean)},
                           {"max", number(r.flipMax)},
                           {"ppd", number(s.pixelsPerDegree)}};
    if (r.hdrFlip)
        flip["exposures"] = {{"start", number(r.exposures.start)},
                             {"stop", number(r.exposures.stop)},
                             {"count", r.exposures.count}};
    return {{"status", statusName(r.status)},
            {"exit_code", r.status},
            {"metric", metricName(s.metric)},
            {"deciding_metric", metricName(decidingMetric(s.metric))},
            {"width", r.width},
            {"height", r.height},
            {"mask", s.mask == MaskMode::Alpha ? "alpha" : "none"},
            {"covered_pixels", r.coveredPixels},
            {"nonfinite_pixels", r.nonfinitePixels},
            {"rmse", number(r.rmse)},
            {"psnr_db", number(r.psnr)},
            {"relmae", number(r.relMae)},
            {"max_error", {{"value", number(r.maxError)}, {"x", r.maxErrorX}, {"y", r.maxErrorY}}},
            {"flip", flip},
            {"percent_over_fail", number(r.percentOverFail)},
            {"thresholds",
             {{"fail", optionalNumber(s.fail)},
              {"warn", optionalNumber(s.warn)},
              {"fail_percent", optionalNumber(s.failPercent)}}}};
}

std::string reportText(const DiffReport& r, const DiffSettings& s) {
    std::string text;
    text += "size          " + std::to_string(r.width) + "x" + std::to_string(r.height) +
            ", covered pixels " + std::to_string(r.coveredPixels) +
            (s.mask == MaskMode::Alpha ? " (reference alpha >= 0.5)\n" : " (no mask)\n");
    if (r.nonfinitePixels > 0)
        text += "non-finite    " + std::to_string(r.nonfinitePixels) + " pixels (NaN/Inf)\n";
    text += "RMSE          " + format("%.6g", r.rmse) + "\n";
    text += "PSNR          " + format("%.3f", r.psnr) + " dB\n";
    text += "relMAE        " + format("%.6g", r.relMae) + "\n";
    text += "max error     " + format("%.6g", r.maxError) + " at (" + std::to_string(r.maxErrorX) +
            ", " + std::to_string(r.maxErrorY) + ")\n";
    text += std::string(r.hdrFlip ? "HDR-FLIP" : "LDR-FLIP") + "      mean " +
            format("%.6f", r.flipMean) + ", max " + format("%.6f", r.flipMax) + " (" +
            format("%.1f", s.pixelsPerDegree) + " ppd";
    if (r.hdrFlip)
        text += ", exposures " + format("%.3f", r.exposures.start) + " to " +
                format("%.3f", r.exposures.stop) + " EV in " + std::to_string(r.exposures.count);
    text += ")\n";
    // An infinite fail threshold is "report only" (pbrview compare without --fail).
    const bool reportOnly = s.fail && std::isinf(*s.fail) && !s.warn;
    if (!reportOnly) {
        text += "over fail     " + format("%.4f", r.percentOverFail) + " % of pixels (" +
                metricName(decidingMetric(s.metric)) + " pixel error > " +
                format("%g", s.fail.value_or(0.0)) + ")\n";
        text += std::string("result        ") + statusName(r.status) + "\n";
    }
    return text;
}

}  // namespace pbr::diff
