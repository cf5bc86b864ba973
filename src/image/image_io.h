// image_io.h — reading and writing images. Every writer is atomic (temporary file in the same
// folder, then rename), so a failed or interrupted write never leaves a half-written file.
// Every reader throws pbr::Error naming the file and what is wrong (missing, corrupt, absurd
// size), never crashes.
#pragma once

#include <filesystem>

#include "core/scene.h"
#include "image/image.h"

namespace pbr {

// Reads .png (8/16-bit; sRGB-decoded to linear through shared color.glsl), .hdr (Radiance RGBE)
// and .exr (OpenEXR, any compression: ZIP, PIZ, DWAA/DWAB, ...). Alpha defaults to 1.
Image loadImage(const std::filesystem::path& path);

// Linear EXR, RGBA (alpha = coverage), ZIP-compressed. Float by default; Half keeps 11
// significant bits (relative error <= 2^-11) at half the size, enough for committed references.
enum class ExrPrecision { Float, Half };
void saveExr(const Image& image, const std::filesystem::path& path,
             ExrPrecision precision = ExrPrecision::Float);

// 8-bit sRGB PNG of the linear image: exposure (EV), tone map (shared tonemap.glsl) and sRGB
// encode; alpha is written as coverage.
void savePng(const Image& image, const std::filesystem::path& path, float exposureEv, int tonemap);

// Chooses saveExr or savePng by extension (.exr / .png); anything else is a pbr::Error.
void saveImage(const Image& image, const std::filesystem::path& path, float exposureEv,
               int tonemap);

// A rendered frame as a user sees it: EXR keeps alpha = coverage; PNG applies the view's
// exposure and tone map, and is opaque unless the background is transparent (a PNG whose
// environment background had alpha 0 would show no background in any viewer).
void saveRender(const Image& image, const std::filesystem::path& path, const View& view);

}  // namespace pbr
