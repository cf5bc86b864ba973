# pbr_image: image load/save (stb_image for PNG, own RGBE reader, OpenEXR) and environments.
find_package(OpenEXR REQUIRED)
find_package(ZLIB REQUIRED)  # PNG deflate (stb_impl.cpp); zlib1g-dev
add_library(pbr_image STATIC
    atomic_write.cpp
    environment.cpp
    exr_io.cpp
    hdr_io.cpp
    image_io.cpp
    png_io.cpp
    stb_impl.cpp)
target_include_directories(pbr_image SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(pbr_image PUBLIC pbr_core PRIVATE OpenEXR::OpenEXR ZLIB::ZLIB)
target_compile_options(pbr_image PRIVATE ${PBR_SHARED_WARNINGS})
