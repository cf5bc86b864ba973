#include "gl/context.h"

#include <glad/gl.h>

#include "core/error.h"

namespace pbr::gl {

namespace {

// The context glad's pointers currently belong to.
const Context* g_loadedContext = nullptr;

GLADapiproc loadThrough(void* userptr, const char* name) {
    return reinterpret_cast<GLADapiproc>(static_cast<const Context*>(userptr)->procAddress(name));
}

}  // namespace

Backend parseBackend(const std::string& name) {
    if (name == "osmesa") return Backend::OSMesa;
    if (name == "egl") return Backend::Egl;
    throw Error("backend '" + name + "' is unknown (use osmesa or egl)");
}

const char* backendName(Backend backend) {
    return backend == Backend::Egl ? "egl" : "osmesa";
}

Context::~Context() {
    if (g_loadedContext == this) g_loadedContext = nullptr;
}

void Context::makeCurrent() {
    bind();
    if (g_loadedContext == this) return;
    if (gladLoadGLUserPtr(loadThrough, const_cast<Context*>(this)) == 0)
        throw Error("OpenGL: the loader found no usable OpenGL functions in this context");
    if (!GLAD_GL_VERSION_4_5)
        throw Error("OpenGL: 4.5 core is required, the context gives " +
                    std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))));
    g_loadedContext = this;
}

std::string Context::description() const {
    auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return text(GL_RENDERER) + ", OpenGL " + text(GL_VERSION);
}

std::unique_ptr<Context> createHeadlessContext(Backend backend) {
    std::unique_ptr<Context> context =
        backend == Backend::Egl ? createEglContext() : createOSMesaContext();
    context->makeCurrent();
    return context;
}

}  // namespace pbr::gl
