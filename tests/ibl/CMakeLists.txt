# IBL precompute tests under OSMesa: LUTs GPU vs CPU, irradiance against brute force.
add_executable(ibl_tests irradiance_test.cpp lut_test.cpp)
target_link_libraries(ibl_tests PRIVATE pbr_ibl pbr_image GTest::gtest_main)
target_compile_options(ibl_tests PRIVATE ${PBR_SHARED_WARNINGS})
gtest_discover_tests(ibl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
