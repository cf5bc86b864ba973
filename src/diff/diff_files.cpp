// diff_files.cpp — the file side of `pbrview diff` (see diff_files.h).
#include "diff/diff_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.h"
#include "core/shading.h"
#include "diff/diff_report.h"
#include "diff/heatmap.h"
#include "image/image_io.h"

namespace pbr::diff {

namespace {

bool isHdrFile(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".exr" || ext == ".hdr";
}

int finish(int status, const std::string& message, bool json, std::FILE* out, std::FILE* err) {
    std::fprintf(err, "pbrview diff: %s\n", message.c_str());
    if (json) {
        nlohmann::json object = {
            {"status", statusName(status)}, {"exit_code", status}, {"error", message}};
        std::fprintf(out, "%s\n", object.dump(2).c_str());
    }
    return status;
}

}  // namespace

int diffFiles(const DiffFilesOptions& options, std::FILE* out, std::FILE* err) {
    Image test, reference;
    try {
        test = loadImage(options.testPath);
        reference = loadImage(options.referencePath);
    } catch (const Error& e) {
        return finish(kExitUnreadable, e.what(), options.json, out, err);
    }
    bool anyHdr = isHdrFile(options.testPath) || isHdrFile(options.referencePath);
    DiffSettings settings = options.settings;
    settings.hdrFlip = options.hdrFlip.value_or(anyHdr);
    settings.tonemap =
        options.tonemap.value_or(anyHdr ? shading::TONEMAP_NEUTRAL : shading::TONEMAP_LINEAR);
    DiffReport report;
    try {
        report = compareImages(test, reference, settings);
    } catch (const Error& e) {
        return finish(e.exitCode(), e.what(), options.json, out, err);
    }
    if (!options.heatmapPath.empty()) {
        try {
            savePng(flipHeatmap(report.flipMap, report.width, report.height), options.heatmapPath,
                    0.0f, shading::TONEMAP_LINEAR);
        } catch (const Error& e) {
            return finish(kExitFail, e.what(), options.json, out, err);
        }
    }
    if (options.json) {
        nlohmann::json object = reportJson(report, settings);
        object["test"] = options.testPath;
        object["reference"] = options.referencePath;
        if (!options.heatmapPath.empty()) object["heatmap"] = options.heatmapPath;
        std::fprintf(out, "%s\n", object.dump(2).c_str());
    } else {
        std::fprintf(out, "test          %s\nreference     %s\n%s", options.testPath.c_str(),
                     options.referencePath.c_str(), reportText(report, settings).c_str());
        if (!options.heatmapPath.empty())
            std::fprintf(out, "heat map      %s\n", options.heatmapPath.c_str());
    }
    return report.status;
}

}  // namespace pbr::diff
