cmake_minimum_required(VERSION 3.22)
project(pbrview VERSION 0.1.0 LANGUAGES C CXX)

# Every dependency comes from a Debian 12 package listed in .ci/debian-packages.txt.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

# Shared GLSL/C++ sources must stay float-exact: the C++ side is built with these extra warnings
# (../shared/guide/STYLE.md) wherever it compiles shaders/shared/.
set(PBR_SHARED_WARNINGS -Wdouble-promotion -Wconversion -Wshadow)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(third_party)
add_subdirectory(src)

include(CTest)
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
