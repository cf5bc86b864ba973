# pbr_ibl: split-sum image-based lighting: environment cube, prefiltered specular mips,
# irradiance, and the lookup tables (GPU passes in shaders/ibl/, CPU reference of the tables).
add_library(pbr_ibl STATIC
    environment_maps.cpp
    lut_cpu.cpp
    lut_gpu.cpp
    ms_texture.cpp
    irradiance_sh.cpp
    readback.cpp)
target_include_directories(pbr_ibl PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(pbr_ibl PUBLIC pbr_gl pbr_core)
target_compile_options(pbr_ibl PRIVATE ${PBR_SHARED_WARNINGS})
