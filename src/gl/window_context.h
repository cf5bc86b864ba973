// window_context.h — the GLFW window backend of gl::Context, for the GUI. The window owns an
// OpenGL 4.5 core context with a default framebuffer; everything else in pbr_gl (programs,
// the renderer) works the same as under the headless backends.
#pragma once

#include <memory>
#include <string>

#include "gl/context.h"

struct GLFWwindow;

namespace pbr::gl {

class WindowContext final : public Context {
  public:
    // Throws pbr::Error when GLFW cannot open a display or a 4.5 core context. `samples` is the
    // default framebuffer's MSAA sample count (0 = none). Current on return.
    static std::unique_ptr<WindowContext> create(int width, int height, const std::string& title,
                                                 bool visible, int samples);
    ~WindowContext() override;

    GLFWwindow* window() const { return window_; }
    void swapBuffers();
    void* procAddress(const char* name) const override;

  protected:
    void bind() override;

  private:
    explicit WindowContext(GLFWwindow* window) : window_(window) {}
    GLFWwindow* window_;
};

}  // namespace pbr::gl
