add_executable(bsdf_tests
    bsdf_test_util.cpp
    diffuse_moments_test.cpp
    energy_test.cpp
    finite_test.cpp
    golden_test.cpp
    reciprocity_test.cpp
    sampling_test.cpp)
target_link_libraries(bsdf_tests PRIVATE pbr_core GTest::gtest_main)
target_compile_options(bsdf_tests PRIVATE ${PBR_SHARED_WARNINGS} -Wno-conversion -Wno-double-promotion)
gtest_discover_tests(bsdf_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
