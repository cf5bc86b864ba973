// OSMesa backend: Mesa's off-screen rendering library (llvmpipe), opened with dlopen so that a
// machine without it still runs everything else and gets a message naming the package.
#include <dlfcn.h>

#include <GL/osmesa.h>

#include "core/error.h"
#include "gl/context.h"

namespace pbr::gl {

namespace {

const char* const kOSMesaHint = "install the Debian package libosmesa6 (libosmesa6-dev to build)";

class OSMesaContextImpl final : public Context {
  public:
    OSMesaContextImpl() {
        library_ = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
        if (!library_) library_ = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
        if (!library_)
            throw Error(std::string("OSMesa backend: libOSMesa not found; ") + kOSMesaHint);
        createContext_ =
            symbol<decltype(&OSMesaCreateContextAttribs)>("OSMesaCreateContextAttribs");
        makeCurrent_ = symbol<decltype(&OSMesaMakeCurrent)>("OSMesaMakeCurrent");
        destroyContext_ = symbol<decltype(&OSMesaDestroyContext)>("OSMesaDestroyContext");
        getProcAddress_ = symbol<decltype(&OSMesaGetProcAddress)>("OSMesaGetProcAddress");
        const int attributes[] = {OSMESA_FORMAT,
                                  OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS,
                                  0,
                                  OSMESA_PROFILE,
                                  OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION,
                                  kGlMajor,
                                  OSMESA_CONTEXT_MINOR_VERSION,
                                  kGlMinor,
                                  0};
        context_ = createContext_(attributes, nullptr);
        if (!context_) {
            dlclose(library_);
            throw Error(
                "OSMesa backend: no OpenGL 4.5 core context (Mesa 20 or newer is needed); " +
                std::string(kOSMesaHint));
        }
    }

    ~OSMesaContextImpl() override {
        destroyContext_(context_);
        dlclose(library_);
    }

    void* procAddress(const char* name) const override {
        return reinterpret_cast<void*>(getProcAddress_(name));
    }

  protected:
    void bind() override {
        // OSMesa needs a colour buffer to be current; all rendering goes to framebuffer objects,
        // so one pixel is enough.
        if (!makeCurrent_(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1))
            throw Error("OSMesa backend: OSMesaMakeCurrent failed");
    }

  private:
    template <typename F>
    F symbol(const char* name) {
        void* p = dlsym(library_, name);
        if (!p) {
            dlclose(library_);
            throw Error(std::string("OSMesa backend: libOSMesa lacks ") + name + "; " +
                        kOSMesaHint);
        }
        return reinterpret_cast<F>(p);
    }

    void* library_ = nullptr;
    OSMesaContext context_ = nullptr;
    unsigned char buffer_[4] = {0, 0, 0, 0};
    decltype(&OSMesaCreateContextAttribs) createContext_ = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent_ = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext_ = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> createOSMesaContext() {
    return std::make_unique<OSMesaContextImpl>();
}

}  // namespace pbr::gl
