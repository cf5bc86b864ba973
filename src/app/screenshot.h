// screenshot.h — the whole window (panel included) as it is on screen, to an 8-bit PNG.
#pragma once

#include <filesystem>

namespace pbr::app {

// Reads the default framebuffer's back buffer (call after drawing, before swapping) of
// `width` x `height` framebuffer pixels and writes it atomically as PNG (image_io.h). Throws
// pbr::Error naming the file when it cannot be written.
void saveWindowScreenshot(const std::filesystem::path& path, int width, int height);

}  // namespace pbr::app
