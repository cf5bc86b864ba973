# The rasterizer's tests under OSMesa: render smoke tests (coverage, every parameter, furnace,
# determinism), the command line (bad input, outputs) and the accuracy against the path tracer.
add_library(raster_test_util STATIC raster_test_util.cpp)
target_link_libraries(raster_test_util PUBLIC pbr_raster GTest::gtest)
target_compile_definitions(raster_test_util PRIVATE PBRVIEW_EXECUTABLE="$<TARGET_FILE:pbrview>")

add_executable(raster_tests render_test.cpp refine_test.cpp cli_test.cpp closed_mesh_test.cpp sphere_impostor_test.cpp
                            anisotropic_lobe_test.cpp env_rotation_test.cpp)
target_link_libraries(raster_tests PRIVATE raster_test_util GTest::gtest_main)
target_compile_options(raster_tests PRIVATE ${PBR_SHARED_WARNINGS})
gtest_discover_tests(raster_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The per-preset accuracy table (a tool, not a test): build-<dir>/tests/raster/raster_accuracy.
add_executable(raster_accuracy accuracy_tool.cpp)
target_link_libraries(raster_accuracy PRIVATE raster_test_util pbr_trace)
