# pbr_app: the live previewer (GLFW window + Dear ImGui panel over the rasterizer, with the
# reference path tracer progressive in the background). Dear ImGui 1.86 is Debian's libimgui-dev:
# the core comes from its libimgui.a, the GLFW and OpenGL3 backends only as sources in the
# package's examples folder, compiled here (our objects win over the archive's copies, which
# are then never pulled in).
pkg_check_modules(PBR_APP_GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(PBR_APP_IMGUI REQUIRED IMPORTED_TARGET imgui)
set(PBR_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
if(NOT EXISTS "${PBR_IMGUI_BACKENDS}/imgui_impl_glfw.cpp")
    message(FATAL_ERROR "Dear ImGui backend sources missing: install libimgui-dev (Debian 12)")
endif()
add_library(pbr_imgui_backends STATIC
    "${PBR_IMGUI_BACKENDS}/imgui_impl_glfw.cpp"
    "${PBR_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp")
target_include_directories(pbr_imgui_backends PUBLIC /usr/include/imgui/backends)
target_link_libraries(pbr_imgui_backends PUBLIC PkgConfig::PBR_APP_IMGUI PkgConfig::PBR_APP_GLFW)
# Upstream code, kept as shipped: its warnings are not ours to fix.
target_compile_options(pbr_imgui_backends PRIVATE -w)

add_library(pbr_app STATIC
    app.cpp
    async_loader.cpp
    brdf_plots.cpp
    display_pass.cpp
    gui.cpp
    orbit_controls.cpp
    panels.cpp
    reference_view.cpp
    scripted_settings.cpp
    screenshot.cpp)
target_include_directories(pbr_app PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(pbr_app PUBLIC pbr_raster pbr_trace pbr_diff pbr_image pbr_gl pbr_core
                      PRIVATE pbr_imgui_backends Threads::Threads)
target_compile_options(pbr_app PRIVATE ${PBR_SHARED_WARNINGS})
# Dear ImGui's headers as system headers: -Wconversion would flag their inline code, not ours.
target_include_directories(pbr_app SYSTEM PRIVATE /usr/include/imgui /usr/include/imgui/backends)
