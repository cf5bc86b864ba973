#include "gl/window_context.h"

#include <GLFW/glfw3.h>

#include "core/error.h"

namespace pbr::gl {

namespace {
int g_windowCount = 0;
}

std::unique_ptr<WindowContext> WindowContext::create(int width, int height,
                                                     const std::string& title, bool visible,
                                                     int samples) {
    if (g_windowCount == 0 && !glfwInit())
        throw Error(
            "GLFW: cannot initialise (no display? set DISPLAY, or use `pbrview render` "
            "with --backend osmesa|egl for headless work)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kGlMajor);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kGlMinor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SAMPLES, samples);
    GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window) {
        if (g_windowCount == 0) glfwTerminate();
        throw Error("GLFW: cannot create a window with an OpenGL 4.5 core context");
    }
    ++g_windowCount;
    std::unique_ptr<WindowContext> context(new WindowContext(window));
    context->makeCurrent();
    return context;
}

WindowContext::~WindowContext() {
    glfwDestroyWindow(window_);
    if (--g_windowCount == 0) glfwTerminate();
}

void WindowContext::swapBuffers() {
    glfwSwapBuffers(window_);
}

// glfwGetProcAddress answers for the context current on this thread, which bind() made ours.
void* WindowContext::procAddress(const char* name) const {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

void WindowContext::bind() {
    glfwMakeContextCurrent(window_);
}

}  // namespace pbr::gl
