// regression_report.cpp — see regression_report.h. Several ctest processes may fail at once:
// each writes its own folder first and then rebuilds the index from every folder present, so the
// last one to finish writes an index that lists them all.
#include "regression_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/shading.h"
#include "diff/diff_report.h"
#include "diff/heatmap.h"
#include "image/image_io.h"

namespace pbr::regression {

namespace fs = std::filesystem;

namespace {

std::string number(const nlohmann::json& v, const char* format) {
    if (!v.is_number()) return "inf";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, format, v.get<double>());
    return buffer;
}

// Written through a sibling and renamed, so a reader never sees half an index.
void writeTextAtomically(const fs::path& path, const std::string& text) {
    fs::path temp = path;
    temp += ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        if (!out) throw Error("cannot write '" + temp.string() + "'");
    }
    fs::rename(temp, path);
}

void rebuildIndex(const fs::path& reportDir) {
    std::vector<nlohmann::json> failures;
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(reportDir, ec)) {
        fs::path resultPath = entry.path() / "result.json";
        std::ifstream in(resultPath);
        if (!in) continue;
        try {
            failures.push_back(nlohmann::json::parse(in));
        } catch (const nlohmann::json::exception&) {
            continue;  // another process is rewriting it; its own rebuild will list it
        }
    }
    fs::path index = reportDir / "index.html";
    if (failures.empty()) {
        fs::remove(index, ec);
        return;
    }
    std::sort(failures.begin(), failures.end(),
              [](const auto& a, const auto& b) { return a["name"] < b["name"]; });
    std::string html =
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>pbrview image regression"
        "</title>\n<style>body{font-family:sans-serif}td,th{padding:4px 8px;text-align:left;"
        "vertical-align:top}img{width:256px;image-rendering:pixelated}</style></head><body>\n"
        "<h1>pbrview image regression: " +
        std::to_string(failures.size()) +
        " failing scene(s)</h1>\n<p>actual (rasterizer now) | expected (golden) | LDR-FLIP heat "
        "map (magma: black 0, white 1). Re-baseline on purpose with <code>cmake --build "
        "BUILD --target regression_rebaseline</code>.</p>\n<table>\n<tr><th>scene</th><th>"
        "metrics</th><th>actual</th><th>expected</th><th>heat map</th></tr>\n";
    for (const nlohmann::json& f : failures) {
        const std::string name = f["name"];
        const nlohmann::json& r = f["report"];
        html +=
            "<tr><td><b>" + name + "</b></td><td>FLIP mean " + number(r["flip"]["mean"], "%.5f") +
            " &gt; tolerance " + number(f["flip_tolerance"], "%.5f") + "<br>FLIP max " +
            number(r["flip"]["max"], "%.4f") + "<br>relMAE " + number(r["relmae"], "%.5f") +
            "<br>RMSE " + number(r["rmse"], "%.5f") + "<br>PSNR " + number(r["psnr_db"], "%.2f") +
            " dB<br>max error " + number(r["max_error"]["value"], "%.4f") + " at (" +
            std::to_string(r["max_error"]["x"].get<int>()) + ", " +
            std::to_string(r["max_error"]["y"].get<int>()) + ")<br><a href=\"" + name +
            "/result.json\">result.json</a></td>";
        for (const char* file : {"actual.png", "expected.png", "heatmap.png"})
            html += "<td><a href=\"" + name + "/" + file + "\"><img src=\"" + name + "/" + file +
                    "\" alt=\"" + file + "\"></a></td>";
        html += "</tr>\n";
    }
    html += "</table></body></html>\n";
    writeTextAtomically(index, html);
}

}  // namespace

fs::path writeFailure(const fs::path& reportDir, const CheckResult& result,
                      const fs::path& actualPng, const fs::path& goldenPng) {
    fs::path dir = reportDir / result.name;
    fs::create_directories(dir);
    fs::copy_file(actualPng, dir / "actual.png", fs::copy_options::overwrite_existing);
    fs::copy_file(goldenPng, dir / "expected.png", fs::copy_options::overwrite_existing);
    savePng(diff::flipHeatmap(result.report.flipMap, result.report.width, result.report.height),
            dir / "heatmap.png", 0.0f, shading::TONEMAP_LINEAR);
    diff::DiffSettings settings;
    settings.metric = diff::Metric::Flip;
    settings.mask = diff::MaskMode::None;
    settings.fail = result.flipTolerance;
    nlohmann::json json = {{"name", result.name},
                           {"flip_tolerance", result.flipTolerance},
                           {"report", diff::reportJson(result.report, settings)}};
    writeTextAtomically(dir / "result.json", json.dump(2));
    rebuildIndex(reportDir);
    return reportDir / "index.html";
}

void clearFailure(const fs::path& reportDir, const std::string& name) {
    std::error_code ec;
    if (!fs::exists(reportDir / name, ec)) return;
    fs::remove_all(reportDir / name, ec);
    rebuildIndex(reportDir);
}

}  // namespace pbr::regression
