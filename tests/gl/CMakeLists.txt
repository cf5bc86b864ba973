# GL layer tests under OSMesa/EGL: the GLSL-vs-C++ parity of shaders/shared/, every shader
# compiles, and #include errors name the original file and line; sphere_parity_test.cpp the
# same for the unit sphere's hit and frame (shared/sphere.glsl).
add_executable(gl_tests parity_test.cpp sphere_parity_test.cpp shader_include_test.cpp
    float_pass.cpp)
target_link_libraries(gl_tests PRIVATE pbr_ibl pbr_gl pbr_core GTest::gtest_main)
target_compile_definitions(gl_tests PRIVATE
    PBR_TEST_PARITY_FRAG="${CMAKE_CURRENT_SOURCE_DIR}/parity.frag"
    PBR_TEST_SPHERE_PARITY_FRAG="${CMAKE_CURRENT_SOURCE_DIR}/sphere_parity.frag"
    PBR_SHADERS_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_compile_options(gl_tests PRIVATE ${PBR_SHARED_WARNINGS})
gtest_discover_tests(gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
