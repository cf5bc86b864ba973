#include "gl/gl_objects.h"

#include <cstdio>
#include <string>

#include "core/error.h"

namespace pbr::gl {

void checkFramebuffer(const char* what) {
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw Error(
            std::string("OpenGL: framebuffer for ") + what + " incomplete (status 0x" +
                [&] {
                    char b[16];
                    std::snprintf(b, sizeof b, "%x", status);
                    return std::string(b);
                }() +
                ")",
            1);
}

}  // namespace pbr::gl
