# pbr_gl: OpenGL context backends (OSMesa, EGL, GLFW window), shader programs with #include.
# OSMesa and libEGL are opened with dlopen at run time (a missing one is a clear error naming the
# package); only their headers are needed here.
find_path(PBR_OSMESA_INCLUDE GL/osmesa.h REQUIRED)
find_path(PBR_EGL_INCLUDE EGL/egl.h REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
add_library(pbr_gl STATIC
    context.cpp
    context_egl.cpp
    context_osmesa.cpp
    gl_objects.cpp
    program.cpp
    shader_source.cpp
    window_context.cpp)
target_include_directories(pbr_gl PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(pbr_gl PUBLIC pbr_core glad glm::glm PRIVATE PkgConfig::GLFW3 ${CMAKE_DL_LIBS})
target_compile_options(pbr_gl PRIVATE ${PBR_SHARED_WARNINGS})
