find_package(OpenEXR REQUIRED)
add_executable(image_tests
    exr_test.cpp
    hdr_test.cpp
    png_test.cpp
    temp_dir.h)
target_include_directories(image_tests SYSTEM PRIVATE /usr/include/stb)
# OpenEXR directly too: the tests inspect the shipped files' compression.
target_link_libraries(image_tests PRIVATE pbr_image OpenEXR::OpenEXR GTest::gtest_main)
gtest_discover_tests(image_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
