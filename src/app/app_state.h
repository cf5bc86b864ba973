// app_state.h — everything the previewer's panels edit: the Scene both renderers take, plus the
// view mode and the UI-only settings. Panels write here; app.cpp reacts to what changed.
#pragma once

#include <string>

#include "core/scene.h"

namespace pbr::app {

enum class ViewMode { Raster, Traced, Split, Difference };

// "raster" | "trace" | "split" | "diff"; throws pbr::Error for anything else.
ViewMode parseViewMode(const std::string& name);
const char* viewModeName(ViewMode mode);

struct AppState {
    Scene scene;
    ViewMode mode = ViewMode::Raster;
    float splitPosition = 0.5f;  // divider, as a fraction of the view's width (left = raster)
    bool flipDifference = true;  // Difference mode: FLIP heat map, or else |raster - traced|
    int traceDownscale = 2;      // the traced view renders at 1/N of the view's pixels
    // Raster quality: resolution scale of the view and MSAA samples. With adaptiveQuality, frames
    // in which the view changes (drag, slider) render without MSAA at a reduced scale that
    // adapts to a 33 ms frame budget (0.2 to 1, starting at 0.5), and the first still frame at
    // full quality; a still view is not redrawn at all.
    float rasterScale = 1.0f;
    int rasterMsaa = 4;
    bool adaptiveQuality = true;
    // Once the view stands still, refine the raster view pass by pass toward the exact specular
    // lobe (raster::kRefinePasses passes, shaders/raster/refined_specular.glsl).
    bool refineWhenStill = true;
    float plotThetaIDeg = 45.0f;
    bool plotLogScale = true;
    bool showHelp = false;
    // The text fields of the file boxes (what the user typed; applied on "Load"/"Open").
    std::string materialPath = "material.json";
    std::string environmentPath;
    std::string modelPath;
    std::string screenshotPath = "pbrview_screenshot.png";
};

// The model/environment/material names a fresh previewer starts with.
AppState defaultAppState();

}  // namespace pbr::app
