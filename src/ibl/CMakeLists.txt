# pbr_ibl: split-sum image-based lighting: environment cube, prefiltered specular mips,
# irradiance, and the lookup tables (GPU passes in shaders/ibl/, CPU reference of the tables).

# The default lookup tables are computed at build time by the CPU reference (as core's
# Kulla-Conty table), from the shared integrands.
file(GLOB pbr_lut_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/shared/*.glsl")
add_executable(lut_generator lut_generator.cpp lut_cpu.cpp)
target_include_directories(lut_generator PRIVATE "${PROJECT_SOURCE_DIR}/src")
# luts.h names GL textures (glad headers); the generator itself never calls GL.
target_link_libraries(lut_generator PRIVATE pbr_core glad)
set(PBR_LUT_DATA "${CMAKE_CURRENT_BINARY_DIR}/generated/lut_data.inc")
add_custom_command(
    OUTPUT "${PBR_LUT_DATA}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/generated"
    COMMAND lut_generator "${PBR_LUT_DATA}"
    DEPENDS lut_generator ${pbr_lut_sources} "${PROJECT_SOURCE_DIR}/shaders/ibl/lut_integrands.glsl"
    COMMENT "Computing the split-sum lookup tables from shaders/ibl/lut_integrands.glsl")

# The IBL cache's key holds a hash of the bake's C++ sources (ibl_cache.h), made at build time.
set(PBR_BAKE_HASH "${CMAKE_CURRENT_BINARY_DIR}/generated/bake_sources_hash.h")
set(pbr_bake_sources
    "${CMAKE_CURRENT_SOURCE_DIR}/environment_maps.cpp"
    "${CMAKE_CURRENT_SOURCE_DIR}/environment_maps.h"
    "${CMAKE_CURRENT_SOURCE_DIR}/ibl_cache.cpp")
# "|"-separated: a ";" list would be split into several command arguments.
string(REPLACE ";" "|" pbr_bake_source_arg "${pbr_bake_sources}")
add_custom_command(
    OUTPUT "${PBR_BAKE_HASH}"
    COMMAND "${CMAKE_COMMAND}" "-DOUT=${PBR_BAKE_HASH}" "-DSOURCES=${pbr_bake_source_arg}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/hash_sources.cmake"
    DEPENDS ${pbr_bake_sources} "${CMAKE_CURRENT_SOURCE_DIR}/hash_sources.cmake"
    COMMENT "Hashing the IBL bake's sources for the IBL cache key"
    VERBATIM)

add_library(pbr_ibl STATIC
    environment_maps.cpp
    ibl_cache.cpp
    "${PBR_BAKE_HASH}"
    lut_builtin.cpp
    lut_cpu.cpp
    lut_gpu.cpp
    ms_texture.cpp
    irradiance_sh.cpp
    readback.cpp
    "${PBR_LUT_DATA}")
target_include_directories(pbr_ibl PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_include_directories(pbr_ibl PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(pbr_ibl PUBLIC pbr_gl pbr_image pbr_core)
target_compile_options(pbr_ibl PRIVATE ${PBR_SHARED_WARNINGS})
