# pbr_trace: the reference path tracer (CPU, Embree 3 for meshes), shading with the shared BSDF.
find_package(embree 3 REQUIRED)
add_library(pbr_trace STATIC
    environment_map.cpp
    mesh_geometry.cpp
    path_sampler.cpp
    progress.cpp
    sphere_geometry.cpp
    tracer.cpp)
# Loading a Scene's environment and model by name needs the image module and core's mesh loader;
# until both exist the tracer builds without ProgressiveTracer::reset(Scene) / renderTrace.
if(EXISTS "${PROJECT_SOURCE_DIR}/src/image/CMakeLists.txt" AND
   EXISTS "${PROJECT_SOURCE_DIR}/src/core/mesh.cpp")
    target_sources(pbr_trace PRIVATE scene_load.cpp)
    target_link_libraries(pbr_trace PUBLIC pbr_image)
endif()
target_link_libraries(pbr_trace PUBLIC pbr_core embree Threads::Threads)
# -fno-math-errno: sqrt, log and friends never set errno here, so the compiler may inline them
# (sqrtss without the libm call for negative arguments); results are unchanged.
# -fno-trapping-math: nothing here reads the floating-point exception flags, so the compiler may
# compute both sides of a branch and select (the sphere's camera-ray loop vectorizes only so:
# sphereIntersect divides on one side); results are unchanged.
target_compile_options(pbr_trace PRIVATE ${PBR_SHARED_WARNINGS} -fno-math-errno -fno-trapping-math)
