// shader_source.h — GLSL source assembly: `#version 450 core`, defines, and `#include "..."`
// resolved relative to the including file, so the GPU stages include shaders/shared/ exactly as
// src/core/shading.h does. Every file gets its own GLSL source-string number through `#line`
// directives, and rewriteShaderLog() maps the driver's "string:line" back to file names.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pbr::gl {

struct ShaderSource {
    std::string text;                // for glShaderSource
    std::vector<std::string> files;  // GLSL source-string number -> file name shown to people
};

// `path` is absolute or relative to pbr::shadersDir(). `defines` become `#define NAME VALUE`
// lines ("NAME" or "NAME VALUE") after the #version line. `#include <...>` is left alone (the
// bridge uses it only inside `#ifdef __cplusplus`). Throws pbr::Error naming the including file
// and line for a missing include, an include cycle, or a #version in an included file.
ShaderSource loadShaderSource(const std::filesystem::path& path,
                              const std::vector<std::string>& defines = {});

// Replaces the source-string numbers in a Mesa ("0:12(5): error") or NVIDIA ("0(12) : error")
// compile log by file names: "raster/pbr.frag:12(5): error".
std::string rewriteShaderLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace pbr::gl
