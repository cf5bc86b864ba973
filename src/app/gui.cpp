#include "app/gui.h"

#include <cstdlib>

#define GLFW_INCLUDE_NONE  // glad provides the GL declarations
#include <GLFW/glfw3.h>

#include "app/app.h"
#include "core/error.h"

namespace pbr::app {

bool displayAvailable() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!x11 || !*x11) && (!wayland || !*wayland)) return false;
    // $DISPLAY may name a server that is gone: ask GLFW, which connects to it.
    if (!glfwInit()) return false;
    glfwTerminate();
    return true;
}

int runGui(const GuiOptions& options) {
    if (!displayAvailable())
        throw Error(
            "no display: `pbrview gui` needs a window (X11 $DISPLAY or Wayland). For "
            "images without a display use `pbrview render` (or run the GUI under "
            "xvfb-run).");
    App app(options);
    if (options.frames <= 0) {
        while (app.frame()) {
        }
        return 0;
    }
    app.waitUntilReady();
    // Traced views: at least one sample pass, so that the screenshot shows the reference.
    if (app.state().mode != ViewMode::Raster) app.waitForReference(1, 300.0);
    for (int i = 0; i < options.frames; ++i) {
        if (i == options.frames - 1 && !options.screenshot.empty())
            app.requestScreenshot(options.screenshot);
        if (!app.frame()) break;
    }
    return 0;
}

}  // namespace pbr::app
