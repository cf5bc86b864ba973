// `pbrview gui`: the live previewer (src/app). Scripted with --frames for tests and screenshots.
#include "app/gui.h"
#include "cli/command.h"
#include "core/scene.h"

namespace pbr::cli {

namespace {

struct GuiCliOptions {
    app::GuiOptions gui;
    std::string size = "1280x720";
};

void setup(CLI::App& app) {
    auto options = std::make_shared<GuiCliOptions>();
    CLI::App* gui = app.add_subcommand(
        "gui",
        "Open the live previewer: rasterized view, material/environment/model panel, path-traced "
        "reference, split and difference views, BRDF plots. Needs a display (exit 2 without "
        "one; use `pbrview render` there). Mouse: left-drag orbit, right/shift-drag pan, scroll "
        "zoom, double-click or F frame; keys 1-4 view modes, P screenshot, H help, Esc quit.");
    gui->add_option("--size", options->size, "window size WxH in window pixels")
        ->capture_default_str();
    gui->add_option("--model", options->gui.model,
                    "sphere | sphere-mesh | shaderball | a .gltf/.glb path");
    gui->add_option("--material", options->gui.material,
                    "a preset from assets/materials/ or a material .json path");
    gui->add_option("--env", options->gui.environment,
                    "an environment from assets/env/ or a .hdr/.exr path");
    gui->add_option("--scene", options->gui.scene, "a scene .json applied first");
    gui->add_option("--set", options->gui.settings,
                    "key=value as if a slider were moved (repeatable): any material parameter, "
                    "baseColor=r,g,b, model=disney|lambert, exposure, rotation, "
                    "tonemap=linear|aces|neutral, background=env|blur|color:r,g,b, "
                    "view=raster|trace|split|diff, split=0..1, azimuth, elevation, distance, fov, "
                    "thetaI, energyCompensation=true|false, flip=true|false, rasterScale=0.25..1, "
                    "msaa=1|2|4, adaptive=true|false, refine=true|false (refine a still view), "
                    "help=true|false");
    gui->add_option("--frames", options->gui.frames,
                    "scripted run: draw N frames once everything is loaded (in the traced views, "
                    "after the first reference pass), save --screenshot, exit 0")
        ->check(CLI::PositiveNumber);
    gui->add_option("--screenshot", options->gui.screenshot,
                    "with --frames: PNG of the whole window (panel included) after the last frame");
    gui->callback([options]() {
        parseSize(options->size, options->gui.width, options->gui.height);
        setExitCode(app::runGui(options->gui));
    });
}

}  // namespace

PBR_REGISTER_COMMAND(gui, 70, setup);

}  // namespace pbr::cli
