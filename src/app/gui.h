// gui.h — the live previewer's entry points, for `pbrview gui` and for plain `pbrview`.
#pragma once

#include <string>
#include <vector>

namespace pbr::app {

struct GuiOptions {
    int width = 1280;
    int height = 720;
    std::string model;        // empty: the scene default ("sphere")
    std::string material;     // preset name or .json path; empty: the scene default
    std::string environment;  // assets/env name or .hdr/.exr path; empty: the scene default
    std::string scene;        // a scene JSON file applied first (--scene); empty: none
    // `key=value` as if the matching slider had been moved (scripted_settings.h lists the keys).
    std::vector<std::string> settings;
    // > 0: scripted run. Draws this many frames (after the environment is ready), saves the
    // screenshot if one is named, and returns 0.
    int frames = 0;
    std::string screenshot;  // PNG of the whole window (panel included) after the last frame
    bool visible = true;     // false: hidden window (benchmarks)
};

// True when GLFW can open a display here (X11 $DISPLAY or Wayland), checked by initialising it.
bool displayAvailable();

// Opens the window and runs until it is closed (or, scripted, for options.frames frames).
// Throws pbr::Error for bad input (unknown preset, unreadable file, bad --set) and when no
// display is available. Returns the process exit status.
int runGui(const GuiOptions& options);

}  // namespace pbr::app
