# pbr_core: the shared BSDF's C++ side, the scene/material description and its file forms.
add_library(pbr_core STATIC
    albedo.cpp
    camera.cpp
    material_io.cpp
    ms_table.cpp
    paths.cpp
    scene.cpp)
target_include_directories(pbr_core PUBLIC "${PROJECT_SOURCE_DIR}/src" "${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(pbr_core PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_definitions(pbr_core PRIVATE PBRVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(pbr_core PRIVATE ${PBR_SHARED_WARNINGS})
