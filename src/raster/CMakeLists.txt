# pbr_raster: the forward renderer (shaders/raster/) and the one-shot headless render call.
add_library(pbr_raster STATIC renderer.cpp closed_mesh.cpp sphere_impostor.cpp)
target_include_directories(pbr_raster PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(pbr_raster PUBLIC pbr_ibl pbr_gl pbr_image pbr_core)
target_compile_options(pbr_raster PRIVATE ${PBR_SHARED_WARNINGS})
