// reference_table.cpp — see reference_table.h.
#include "reference_table.h"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/material_io.h"
#include "core/mesh.h"
#include "gl/context.h"
#include "image/environment.h"
#include "image/image_io.h"
#include "raster/renderer.h"

namespace pbr::reference {

std::vector<TableRow> measureTable(const std::filesystem::path& refsDir, int supersample,
                                   int refinePasses) {
    const std::vector<std::string> presets = materialPresetNames();
    std::vector<TableRow> rows(presets.size());
    for (size_t p = 0; p < presets.size(); ++p) rows[p].preset = presets[p];
    std::unique_ptr<gl::Context> context = gl::createHeadlessContext(gl::Backend::OSMesa);
    raster::RenderSettings settings;
    settings.supersample = supersample;
    settings.refinePasses = refinePasses;
    for (const std::string& env : referenceEnvironments()) {
        raster::Renderer renderer;
        renderer.setEnvironment(loadEnvironment(env));
        renderer.setSphere();
        for (size_t p = 0; p < presets.size(); ++p) {
            Scene scene = canonicalScene(presets[p], env);
            Image raster = renderer.render(scene, settings);
            Image reference = loadImage(referencePath(refsDir, presets[p], env));
            rows[p].relMae.push_back(coveredRelMae(raster, reference));
        }
    }
    return rows;
}

double targetRelMae(const std::string& environment) {
    return environment == "furnace" ? 0.01 : 0.03;
}

std::map<std::string, double> loadNoise(const std::filesystem::path& refsDir) {
    std::map<std::string, double> noise;
    std::ifstream in(refsDir / "noise.json");
    if (!in) return noise;
    nlohmann::json json = nlohmann::json::parse(in, nullptr, false);
    if (!json.is_object()) return noise;
    for (const auto& [name, entry] : json.items())
        if (entry.is_object() && entry.contains("noiseRelMae") && entry["noiseRelMae"].is_number())
            noise[name] = entry["noiseRelMae"].get<double>();
    return noise;
}

std::string formatTable(const std::vector<TableRow>& rows, const Budgets& budgets,
                        const std::map<std::string, double>& noise) {
    const auto& envs = referenceEnvironments();
    std::string text = "| preset |";
    for (const std::string& env : envs) text += " " + env + " |";
    text += "\n|---|";
    for (size_t e = 0; e < envs.size(); ++e) text += "---|";
    text += "\n";
    char cell[128];
    for (const TableRow& row : rows) {
        text += "| " + row.preset + " |";
        for (size_t e = 0; e < envs.size() && e < row.relMae.size(); ++e) {
            std::snprintf(cell, sizeof cell, " %.4f", row.relMae[e]);
            text += cell;
            auto preset = budgets.find(row.preset);
            if (preset != budgets.end()) {
                double budget = preset->second.at(envs[e]).relMae;
                std::snprintf(cell, sizeof cell, " (budget %.3f%s)", budget,
                              budget > targetRelMae(envs[e]) ? ", MISSES TARGET" : "");
                text += cell;
            }
            auto n = noise.find(row.preset + "_" + envs[e]);
            if (n != noise.end()) {
                std::snprintf(cell, sizeof cell, " [ref noise %.3f]", n->second);
                text += cell;
            }
            text += " |";
        }
        text += "\n";
    }
    return text;
}

}  // namespace pbr::reference
