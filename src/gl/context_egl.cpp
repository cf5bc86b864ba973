// EGL backend, pbuffer-less: a surfaceless context (EGL_KHR_surfaceless_context) that renders
// into framebuffer objects. The display comes from $EGL_PLATFORM when set (Mesa reads it, e.g.
// EGL_PLATFORM=surfaceless reaches llvmpipe here), else from the first EGL device
// (EGL_EXT_device_enumeration: the GPU of a headless server), else from Mesa's surfaceless
// platform. libEGL is opened with dlopen so that a machine without it gets a clear message.
#include <dlfcn.h>

#include <cstdlib>
#include <cstring>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "core/error.h"
#include "gl/context.h"

namespace pbr::gl {

namespace {

const char* const kEglHint =
    "install the Debian packages libegl1 and libegl-mesa0 (libegl-dev to build)";

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

class EglContextImpl final : public Context {
  public:
    EglContextImpl() {
        library_ = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
        if (!library_) throw Error(std::string("EGL backend: libEGL.so.1 not found; ") + kEglHint);
        getProcAddress_ =
            reinterpret_cast<decltype(&eglGetProcAddress)>(dlsym(library_, "eglGetProcAddress"));
        if (!getProcAddress_) fail("libEGL lacks eglGetProcAddress");
        auto getDisplay = load<decltype(&eglGetDisplay)>("eglGetDisplay");
        auto queryString = load<decltype(&eglQueryString)>("eglQueryString");
        auto initialize = load<decltype(&eglInitialize)>("eglInitialize");
        auto bindApi = load<decltype(&eglBindAPI)>("eglBindAPI");
        auto chooseConfig = load<decltype(&eglChooseConfig)>("eglChooseConfig");
        auto createContext = load<decltype(&eglCreateContext)>("eglCreateContext");
        makeCurrent_ = load<decltype(&eglMakeCurrent)>("eglMakeCurrent");
        destroyContext_ = load<decltype(&eglDestroyContext)>("eglDestroyContext");
        terminate_ = load<decltype(&eglTerminate)>("eglTerminate");

        const char* clientExtensions = queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            getProcAddress_("eglGetPlatformDisplayEXT"));
        const char* platformVariable = std::getenv("EGL_PLATFORM");
        if (platformVariable && *platformVariable) {
            display_ = getDisplay(EGL_DEFAULT_DISPLAY);
        } else if (getPlatformDisplay &&
                   hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
            auto queryDevices =
                reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(getProcAddress_("eglQueryDevicesEXT"));
            EGLDeviceEXT devices[8];
            EGLint count = 0;
            if (queryDevices && queryDevices(8, devices, &count) && count > 0)
                display_ = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
        }
        if (display_ == EGL_NO_DISPLAY && getPlatformDisplay &&
            hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
            display_ =
                getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display_ == EGL_NO_DISPLAY) fail("no EGL display (no device, no surfaceless platform)");
        EGLint major = 0, minor = 0;
        if (!initialize(display_, &major, &minor)) {
            display_ = EGL_NO_DISPLAY;
            fail("eglInitialize failed");
        }
        if (!hasExtension(queryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
            fail("the display lacks EGL_KHR_surfaceless_context");
        if (!bindApi(EGL_OPENGL_API)) fail("the display has no desktop OpenGL (eglBindAPI)");
        // The context never draws to a surface, but EGL 1.4 wants a config; any OpenGL one.
        const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                           EGL_PBUFFER_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configCount = 0;
        if (!chooseConfig(display_, configAttributes, &config, 1, &configCount) || configCount < 1)
            config = nullptr;  // EGL_KHR_no_config_context (Mesa) accepts EGL_NO_CONFIG_KHR
        const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                            kGlMajor,
                                            EGL_CONTEXT_MINOR_VERSION,
                                            kGlMinor,
                                            EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                            EGL_NONE};
        context_ = createContext(display_, config, EGL_NO_CONTEXT, contextAttributes);
        if (context_ == EGL_NO_CONTEXT) fail("no OpenGL 4.5 core context (eglCreateContext)");
    }

    ~EglContextImpl() override { release(); }

    void* procAddress(const char* name) const override {
        return reinterpret_cast<void*>(getProcAddress_(name));
    }

  protected:
    void bind() override {
        if (!makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw Error("EGL backend: eglMakeCurrent failed");
    }

  private:
    template <typename F>
    F load(const char* name) {
        void* p = dlsym(library_, name);
        if (!p) fail(std::string("libEGL lacks ") + name);
        return reinterpret_cast<F>(p);
    }

    [[noreturn]] void fail(const std::string& what) {
        release();
        throw Error("EGL backend: " + what + "; " + kEglHint);
    }

    void release() {
        if (display_ != EGL_NO_DISPLAY) {
            if (makeCurrent_)
                makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context_ != EGL_NO_CONTEXT) destroyContext_(display_, context_);
            terminate_(display_);
        }
        display_ = EGL_NO_DISPLAY;
        context_ = EGL_NO_CONTEXT;
        if (library_) dlclose(library_);
        library_ = nullptr;
    }

    void* library_ = nullptr;
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    decltype(&eglGetProcAddress) getProcAddress_ = nullptr;
    decltype(&eglMakeCurrent) makeCurrent_ = nullptr;
    decltype(&eglDestroyContext) destroyContext_ = nullptr;
    decltype(&eglTerminate) terminate_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> createEglContext() {
    return std::make_unique<EglContextImpl>();
}

}  // namespace pbr::gl
