# IBL precompute tests under OSMesa: LUTs GPU vs CPU, irradiance against brute force.
add_executable(ibl_tests irradiance_test.cpp lut_test.cpp)
target_link_libraries(ibl_tests PRIVATE pbr_ibl pbr_image GTest::gtest_main)
target_compile_options(ibl_tests PRIVATE ${PBR_SHARED_WARNINGS})
gtest_discover_tests(ibl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The on-disk IBL cache: hits bit-identical to bakes, damaged entries re-baked, keys, bounds.
add_executable(ibl_cache_tests ibl_cache_test.cpp)
target_include_directories(ibl_cache_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/image")
target_link_libraries(ibl_cache_tests PRIVATE pbr_raster pbr_image GTest::gtest_main)
target_compile_options(ibl_cache_tests PRIVATE ${PBR_SHARED_WARNINGS})
gtest_discover_tests(ibl_cache_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
