# Every file in shaders/shared/ must compile as GLSL 4.50 core too (the C++ side is compiled by
# every target that includes src/core/shading.h). glslangValidator is the Khronos reference
# front end (Debian glslang-tools); each test compiles a fragment shader that includes the file
# after bridge.glsl, with the host hook energy.glsl expects. glslangValidator resolves #include
# only when it targets SPIR-V, hence -G (OpenGL SPIR-V) and the explicit location and binding.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
file(GLOB shared_glsl CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/shared/*.glsl")
foreach(source IN LISTS shared_glsl)
    get_filename_component(name "${source}" NAME_WE)
    set(wrapper "${CMAKE_CURRENT_BINARY_DIR}/check_${name}.frag")
    file(WRITE "${wrapper}"
"#version 450 core
#extension GL_GOOGLE_include_directive : require
#include \"bridge.glsl\"
layout(binding = 0) uniform sampler2D uMsTable;
vec2 msTableTexel(int ix, int iy) { return texelFetch(uMsTable, ivec2(ix, iy), 0).xy; }
#include \"${name}.glsl\"
layout(location = 0) out vec4 fragColor;
void main() { fragColor = vec4(0.0f); }
")
    add_test(NAME glsl_compiles_${name}
             COMMAND "${GLSLANG_VALIDATOR}" -G -o /dev/null -I${PROJECT_SOURCE_DIR}/shaders/shared "${wrapper}")
endforeach()
