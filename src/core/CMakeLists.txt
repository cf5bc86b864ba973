# pbr_core: the shared BSDF's C++ side, the scene/material description and its file forms.

# The Kulla-Conty table is computed at build time from the shared integrand.
file(GLOB pbr_shared_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/shared/*.glsl")
add_executable(ms_table_generator ms_table_generator.cpp ms_table.cpp)
target_include_directories(ms_table_generator PRIVATE "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(ms_table_generator PRIVATE glm::glm)
target_compile_definitions(ms_table_generator PRIVATE PBR_MS_TABLE_GENERATOR)
set(PBR_MS_TABLE_DATA "${CMAKE_CURRENT_BINARY_DIR}/generated/ms_table_data.inc")
add_custom_command(
    OUTPUT "${PBR_MS_TABLE_DATA}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/generated"
    COMMAND ms_table_generator "${PBR_MS_TABLE_DATA}"
    DEPENDS ms_table_generator ${pbr_shared_sources}
    COMMENT "Computing the multiple-scattering table from shaders/shared/energy.glsl")

add_library(pbr_core STATIC
    albedo.cpp
    camera.cpp
    material_io.cpp
    ms_table.cpp
    paths.cpp
    scene.cpp
    "${PBR_MS_TABLE_DATA}")
target_include_directories(pbr_core PUBLIC "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}/shaders")
target_include_directories(pbr_core PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(pbr_core PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_definitions(pbr_core PRIVATE PBRVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(pbr_core PRIVATE ${PBR_SHARED_WARNINGS})

# glTF loading (mesh.cpp): Debian's tinygltf header, compiled in mesh.cpp (TINYGLTF_IMPLEMENTATION)
# without its stb_image part; the package's shared library is not needed.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
target_sources(pbr_core PRIVATE mesh.cpp)
target_include_directories(pbr_core SYSTEM PRIVATE "${TINYGLTF_INCLUDE_DIR}")
