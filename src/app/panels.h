// panels.h — the ImGui side panel: material, environment, model, view and plots sections.
// The panel edits AppState directly (a slider moves a value; the next frame draws it) and
// returns the requests that need the application (loading files, screenshots, reframing).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/app_state.h"
#include "app/brdf_plots.h"

namespace pbr::app {

struct PanelRequests {
    std::optional<std::string> environment;  // name or path to load
    std::optional<std::string> model;        // name or path to load
    bool screenshot = false;
    bool reframe = false;
};

// What the panel shows but does not own.
struct PanelStatus {
    std::string environment, model;  // what is on screen
    bool environmentLoading = false, modelLoading = false;
    std::string loadingWhat;
    float frameMs = 0.0f, fps = 0.0f;
    int viewWidth = 0, viewHeight = 0;
    int tracedSpp = 0;
    double tracedSeconds = 0.0;
    int refinePercent = 0;  // of the still view's refinement done (0: the live split-sum frame)
    std::string message;    // last error or confirmation, shown in the panel
};

// The material's origin for the reset buttons, and the plots' cached curves.
struct MaterialUi {
    Material reference;  // what "reset" restores (the preset or file last loaded)
    std::string referenceName = "red_plastic";
    std::vector<std::string> presets;
    std::vector<std::string> environments;
    std::string message;  // the material section's last message
    // Plot caches: recomputed when the material (or theta_i) changes.
    Material plottedMaterial{};
    bool plottedEnergyCompensation = false;
    float plottedThetaI = -1.0f;
    bool plotsValid = false;
    std::vector<CurveSample> slice, albedo;
};

// Draws the panel as a window over the left `width` window pixels, full height.
PanelRequests drawPanel(AppState& state, MaterialUi& ui, const PanelStatus& status, float width,
                        float height);

// The help overlay (keys and mouse), centred in the view.
void drawHelpOverlay(bool* open);

// Lists the keys of the help overlay (one line each), also printed by `pbrview gui --help`.
const char* helpText();

}  // namespace pbr::app
