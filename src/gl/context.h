// context.h — one interface over the OpenGL context backends: OSMesa and EGL for headless
// rendering (context_osmesa.cpp, context_egl.cpp) and a GLFW window for the GUI
// (window_context.h). Every backend gives an OpenGL 4.5 core context; after makeCurrent() the
// glad loader points at that context's functions.
#pragma once

#include <memory>
#include <string>

namespace pbr::gl {

enum class Backend { OSMesa, Egl };

// "osmesa" | "egl"; throws pbr::Error (exit 2) for anything else.
Backend parseBackend(const std::string& name);
const char* backendName(Backend backend);

// The GL version every backend asks for: the shaders are `#version 450 core`.
constexpr int kGlMajor = 4;
constexpr int kGlMinor = 5;

class Context {
  public:
    virtual ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    // Makes the context current on this thread and (re)points glad at its functions: OSMesa
    // returns its own entry points, EGL those of libglvnd, so a process holding both must reload.
    void makeCurrent();
    // The backend's get-proc-address (OSMesaGetProcAddress, eglGetProcAddress, ...).
    virtual void* procAddress(const char* name) const = 0;
    // e.g. "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6".
    std::string description() const;

  protected:
    Context() = default;
    virtual void bind() = 0;  // the backend's own make-current
};

// A headless context, current on return. Throws pbr::Error naming the Debian package to install
// when the backend's library is missing or gives no 4.5 core context. Headless contexts have no
// default framebuffer worth drawing to: render into framebuffer objects.
std::unique_ptr<Context> createHeadlessContext(Backend backend);

// Backends, for createHeadlessContext (declared here so that each lives in its own file).
std::unique_ptr<Context> createOSMesaContext();
std::unique_ptr<Context> createEglContext();

}  // namespace pbr::gl
