#include "app/panels.h"

#include <cstdio>
#include <fstream>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/error.h"
#include "core/material_io.h"
#include "image/atomic_write.h"

namespace pbr::app {

namespace {

void tooltip(const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void saveMaterialFile(const Material& material, const std::string& path) {
    std::string text = materialToJson(material).dump(2) + "\n";
    detail::atomicWrite(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        if (!out) throw Error(path + ": cannot write the material");
    });
}

void materialSection(AppState& state, MaterialUi& ui) {
    Material& m = state.scene.material;
    if (ImGui::BeginCombo("preset", ui.referenceName.c_str())) {
        for (const std::string& name : ui.presets) {
            if (ImGui::Selectable(name.c_str(), name == ui.referenceName)) {
                try {
                    m = loadMaterial(name);
                    ui.reference = m;
                    ui.referenceName = name;
                    ui.message.clear();
                } catch (const Error& e) {
                    ui.message = e.what();
                }
            }
        }
        ImGui::EndCombo();
    }
    tooltip("the presets in assets/materials/");
    ImGui::SameLine();
    if (ImGui::Button("reset all")) m = ui.reference;
    tooltip("every parameter back to the preset or file last loaded");

    // baseColor is stored linear; the picker shows display (sRGB) values, as colour pickers do.
    glm::vec3 display = shading::srgbEncode(m.baseColor);
    float picker[3] = {display.x, display.y, display.z};
    if (ImGui::ColorEdit3("baseColor", picker, ImGuiColorEditFlags_Float))
        m.baseColor = shading::srgbDecode(glm::vec3(picker[0], picker[1], picker[2]));
    tooltip("diffuse albedo (dielectrics) or F0 (metals); stored linear Rec.709");
    ImGui::SameLine();
    if (ImGui::SmallButton("R##baseColor")) m.baseColor = ui.reference.baseColor;
    tooltip("reset baseColor");

    int model = m.model;
    ImGui::RadioButton("Disney", &model, shading::MATERIAL_MODEL_DISNEY);
    ImGui::SameLine();
    ImGui::RadioButton("Lambert", &model, shading::MATERIAL_MODEL_LAMBERT);
    tooltip("Lambert ignores everything but baseColor: f = baseColor / pi");
    m.model = model;

    for (const MaterialParameter& p : materialParameters()) {
        ImGui::PushID(p.name);
        ImGui::SliderFloat(p.name, &(m.*p.field), p.min, p.max, "%.3f",
                           ImGuiSliderFlags_AlwaysClamp);
        tooltip(p.description);
        ImGui::SameLine();
        if (ImGui::SmallButton("R")) m.*p.field = ui.reference.*p.field;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("reset %s to %.3f", p.name,
                              static_cast<double>(ui.reference.*p.field));
        ImGui::PopID();
    }

    ImGui::InputText("##materialPath", &state.materialPath);
    tooltip("a material JSON file (material_io.h)");
    ImGui::SameLine();
    if (ImGui::Button("load")) {
        try {
            m = loadMaterial(state.materialPath);
            ui.reference = m;
            ui.referenceName = state.materialPath;
            ui.message = "loaded " + state.materialPath;
        } catch (const Error& e) {
            ui.message = e.what();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button("save")) {
        try {
            saveMaterialFile(m, state.materialPath);
            ui.message = "saved " + state.materialPath;
        } catch (const std::exception& e) {
            ui.message = e.what();
        }
    }
    if (!ui.message.empty()) ImGui::TextWrapped("%s", ui.message.c_str());
}

void environmentSection(AppState& state, MaterialUi& ui, const PanelStatus& status,
                        PanelRequests& requests) {
    View& view = state.scene.view;
    if (ImGui::BeginCombo("environment", status.environment.c_str())) {
        for (const std::string& name : ui.environments)
            if (ImGui::Selectable(name.c_str(), name == status.environment))
                requests.environment = name;
        ImGui::EndCombo();
    }
    tooltip("assets/env/; or open a .hdr/.exr below, or drop one on the window");
    ImGui::InputText("##envPath", &state.environmentPath);
    ImGui::SameLine();
    if (ImGui::Button("open##env") && !state.environmentPath.empty())
        requests.environment = state.environmentPath;
    if (status.environmentLoading) {
        // Indeterminate progress: the load runs on a worker thread, the IBL bake is one frame.
        float phase = static_cast<float>(ImGui::GetTime());
        ImGui::ProgressBar(-phase, ImVec2(-1.0f, 0.0f), "loading environment...");
    }
    ImGui::SliderFloat("exposure (EV)", &view.exposureEv, -6.0f, 6.0f, "%.2f");
    tooltip("display exposure: radiance x 2^EV before tone mapping");
    ImGui::SliderFloat("rotation", &state.scene.environmentRotationDeg, -180.0f, 180.0f,
                       "%.1f deg");
    tooltip("turns the environment about +Y");
    const int tonemaps[] = {shading::TONEMAP_LINEAR, shading::TONEMAP_ACES,
                            shading::TONEMAP_NEUTRAL};
    if (ImGui::BeginCombo("tone mapper", tonemapName(view.tonemap))) {
        for (int t : tonemaps)
            if (ImGui::Selectable(tonemapName(t), t == view.tonemap)) view.tonemap = t;
        ImGui::EndCombo();
    }
    int background = static_cast<int>(view.background.kind);
    ImGui::RadioButton("env", &background, static_cast<int>(BackgroundKind::Environment));
    ImGui::SameLine();
    ImGui::RadioButton("blurred", &background, static_cast<int>(BackgroundKind::Blurred));
    ImGui::SameLine();
    ImGui::RadioButton("solid", &background, static_cast<int>(BackgroundKind::Color));
    view.background.kind = static_cast<BackgroundKind>(background);
    if (view.background.kind == BackgroundKind::Color) {
        glm::vec3 encoded = shading::srgbEncode(view.background.color);
        float picker[3] = {encoded.x, encoded.y, encoded.z};
        if (ImGui::ColorEdit3("background", picker, ImGuiColorEditFlags_Float))
            view.background.color = shading::srgbDecode(glm::vec3(picker[0], picker[1], picker[2]));
    }
}

void modelSection(AppState& state, const PanelStatus& status, PanelRequests& requests) {
    for (const char* name : {"sphere", "shaderball"}) {
        if (ImGui::RadioButton(name, status.model == name)) requests.model = std::string(name);
        ImGui::SameLine();
    }
    if (ImGui::Button("frame (F)")) requests.reframe = true;
    ImGui::InputText("##modelPath", &state.modelPath);
    tooltip("a .gltf/.glb file; or drop one on the window");
    ImGui::SameLine();
    if (ImGui::Button("open##model") && !state.modelPath.empty()) requests.model = state.modelPath;
    if (status.modelLoading)
        ImGui::ProgressBar(-static_cast<float>(ImGui::GetTime()), ImVec2(-1.0f, 0.0f),
                           "loading model...");
    ImGui::Checkbox("energy compensation", &state.scene.energyCompensation);
    tooltip("Kulla-Conty multiple-scattering compensation of the GGX lobes");
}

void viewSection(AppState& state, const PanelStatus& status, PanelRequests& requests) {
    int mode = static_cast<int>(state.mode);
    ImGui::RadioButton("raster (1)", &mode, static_cast<int>(ViewMode::Raster));
    ImGui::SameLine();
    ImGui::RadioButton("traced (2)", &mode, static_cast<int>(ViewMode::Traced));
    ImGui::RadioButton("split (3)", &mode, static_cast<int>(ViewMode::Split));
    ImGui::SameLine();
    ImGui::RadioButton("difference (4)", &mode, static_cast<int>(ViewMode::Difference));
    state.mode = static_cast<ViewMode>(mode);
    if (state.mode == ViewMode::Difference) {
        ImGui::Checkbox("FLIP heat map", &state.flipDifference);
        tooltip("LDR-FLIP of the two display images (magma); off: |raster - traced| x 4");
    }
    ImGui::SliderFloat("raster scale", &state.rasterScale, 0.25f, 1.0f, "%.2f");
    tooltip("resolution of the raster view relative to the window");
    ImGui::SameLine();
    ImGui::Checkbox("adaptive", &state.adaptiveQuality);
    tooltip(
        "while the view changes: no MSAA, resolution lowered to keep 33 ms frames; full "
        "quality once still");
    ImGui::Checkbox("refine when still", &state.refineWhenStill);
    tooltip(
        "once the view stands still, replace the split-sum specular and clearcoat pass by pass "
        "with the exact lobes, importance sampled (1024 samples, shown once all are in)");
    if (status.refinePercent > 0) ImGui::Text("refined: %d%%", status.refinePercent);
    const int msaaChoices[] = {1, 2, 4};
    for (int samples : msaaChoices) {
        char label[16];
        std::snprintf(label, sizeof label, "%dx MSAA", samples);
        ImGui::RadioButton(label, &state.rasterMsaa, samples);
        if (samples != 4) ImGui::SameLine();
    }
    ImGui::SliderInt("trace 1/N res", &state.traceDownscale, 1, 8);
    tooltip("the path tracer renders at 1/N of the view's width and height");
    if (state.mode != ViewMode::Raster)
        ImGui::Text("reference: %d spp, %.1f s", status.tracedSpp, status.tracedSeconds);
    ImGui::InputText("##shotPath", &state.screenshotPath);
    ImGui::SameLine();
    if (ImGui::Button("screenshot (P)")) requests.screenshot = true;
    ImGui::Checkbox("help (H)", &state.showHelp);
}

void plotSection(AppState& state, MaterialUi& ui, float width) {
    ImGui::SliderFloat("theta_i", &state.plotThetaIDeg, 0.0f, 89.0f, "%.1f deg");
    tooltip("incidence angle of the polar plot (yellow line)");
    ImGui::SameLine();
    ImGui::Checkbox("log", &state.plotLogScale);
    const Material& m = state.scene.material;
    bool materialChanged =
        !ui.plotsValid || ui.plottedEnergyCompensation != state.scene.energyCompensation ||
        ui.plottedMaterial.baseColor != m.baseColor || ui.plottedMaterial.model != m.model;
    for (const MaterialParameter& p : materialParameters())
        materialChanged = materialChanged || ui.plottedMaterial.*p.field != m.*p.field;
    if (materialChanged) {
        // 24 angles x 1024 samples: ~25k BSDF samples, a few ms, so dragging a slider stays live.
        ui.albedo = albedoCurve(m, state.scene.energyCompensation, 24, 1024);
    }
    if (materialChanged || ui.plottedThetaI != state.plotThetaIDeg)
        ui.slice = incidencePlaneSlice(m, state.scene.energyCompensation, state.plotThetaIDeg, 181);
    ui.plottedMaterial = m;
    ui.plottedEnergyCompensation = state.scene.energyCompensation;
    ui.plottedThetaI = state.plotThetaIDeg;
    ui.plotsValid = true;
    ImGui::TextUnformatted("BRDF in the incidence plane (r, g, b)");
    drawPolarPlot("polar", ui.slice, state.plotThetaIDeg, state.plotLogScale, width);
    ImGui::TextUnformatted("directional albedo over theta_o (0..90 deg)");
    drawAlbedoPlot("albedo", ui.albedo, width, width * 0.4f);
}

}  // namespace

PanelRequests drawPanel(AppState& state, MaterialUi& ui, const PanelStatus& status, float width,
                        float height) {
    PanelRequests requests;
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::Begin("pbrview", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    ImGui::Text("%.1f ms  %.0f fps  view %dx%d", static_cast<double>(status.frameMs),
                static_cast<double>(status.fps), status.viewWidth, status.viewHeight);
    ImGui::PushItemWidth(width * 0.5f);
    if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen))
        materialSection(state, ui);
    if (ImGui::CollapsingHeader("Environment", ImGuiTreeNodeFlags_DefaultOpen))
        environmentSection(state, ui, status, requests);
    if (ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen))
        modelSection(state, status, requests);
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen))
        viewSection(state, status, requests);
    if (ImGui::CollapsingHeader("BRDF plots", ImGuiTreeNodeFlags_DefaultOpen))
        plotSection(state, ui, ImGui::GetContentRegionAvail().x);
    ImGui::PopItemWidth();
    if (!status.message.empty()) ImGui::TextWrapped("%s", status.message.c_str());
    ImGui::End();
    return requests;
}

const char* helpText() {
    return "left drag          orbit\n"
           "right / shift drag pan\n"
           "scroll             zoom\n"
           "double-click, F    frame the model\n"
           "1 2 3 4            raster / traced / split / difference\n"
           "drag the divider   move the split\n"
           "P                  screenshot (PNG, whole window)\n"
           "H, F1              this help\n"
           "Esc                quit\n"
           "drop a file        .hdr/.exr environment, .gltf/.glb model, .json material";
}

void drawHelpOverlay(bool* open) {
    if (!*open) return;
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("help", open,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        ImGui::TextUnformatted(helpText());
    }
    ImGui::End();
}

}  // namespace pbr::app
