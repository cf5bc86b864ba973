// What `pbrview` does with no subcommand: with a display, open the previewer on the default
// scene; without one, render the default scene headless (OSMesa) and say where the image went.
#include <cstdio>
#include <filesystem>

#include "app/gui.h"
#include "cli/command.h"
#include "core/scene.h"
#include "image/image_io.h"
#include "raster/renderer.h"

namespace pbr::cli {

namespace {

// build/default.png when run as build/pbrview: next to the executable, never in the caller's
// source tree.
std::filesystem::path defaultOutputPath() {
    std::error_code error;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return std::filesystem::current_path() / "default.png";
    return exe.parent_path() / "default.png";
}

}  // namespace

void runDefault(CLI::App&) {
    if (app::displayAvailable()) {
        std::printf("pbrview: opening the previewer (run `pbrview --help` for the subcommands)\n");
        setExitCode(app::runGui({}));
        return;
    }
    Scene scene = defaultScene();
    std::printf(
        "pbrview: no display; rendering the default scene headless (sphere, red_plastic, "
        "%s environment, %dx%d, OSMesa)\n",
        scene.environment.c_str(), scene.view.width, scene.view.height);
    Image image = raster::renderRaster(scene, gl::Backend::OSMesa);
    std::filesystem::path out = defaultOutputPath();
    saveRender(image, out, scene.view);
    std::printf(
        "pbrview: wrote %s\n(run `pbrview --help` for the subcommands, `pbrview gui` "
        "for the previewer)\n",
        out.string().c_str());
}

}  // namespace pbr::cli
