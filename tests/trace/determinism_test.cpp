// Same seed -> bit-identical images whatever the thread count and however the samples are split
// into passes (per-pixel, per-sample seeding).
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include "trace_test_util.h"

namespace pbr::test {
namespace {

bool identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec4)) == 0;
}

TEST(Determinism, OneAndTwoThreadsAreBitIdentical) {
    Material m = shading::makeDefaultMaterial();
    m.roughness = 0.4f;
    m.clearcoat = 0.5f;
    Scene scene = sphereScene(m, 40);  // not a multiple of the tile size: partial tiles too
    scene.view.width = 37;
    trace::TraceOptions one;
    one.threads = 1;
    one.seed = 11;
    trace::TraceOptions two = one;
    two.threads = 2;
    Image env = sunSkyEnvironment();
    Image a = traceScene(scene, env, 8, one).image;
    Image b = traceScene(scene, env, 8, two).image;
    EXPECT_TRUE(identical(a, b));

    // 8 samples as 3 + 5 in two passes on 2 threads: the same image again.
    trace::ProgressiveTracer tracer(two);
    tracer.reset(scene, std::make_shared<trace::EnvironmentMap>(env),
                 trace::TraceGeometry::makeSphere());
    tracer.addSamples(3);
    tracer.addSamples(5);
    EXPECT_EQ(tracer.samplesPerPixel(), 8);
    EXPECT_TRUE(identical(a, tracer.image()));

    // And a different seed gives a different image (the test can fail).
    trace::TraceOptions other = one;
    other.seed = 12;
    EXPECT_FALSE(identical(a, traceScene(scene, env, 8, other).image));
}

TEST(Determinism, MeshPathIsBitIdenticalAcrossThreadCounts) {
    auto mesh = trace::TraceGeometry::makeMesh(uvSphereMesh(32, 16));
    Material glass = shading::makeDefaultMaterial();
    glass.transmission = 1.0f;
    glass.roughness = 0.1f;
    Scene scene = sphereScene(glass, 24);
    trace::TraceOptions one;
    one.threads = 1;
    trace::TraceOptions two = one;
    two.threads = 2;
    Image env = sunSkyEnvironment();
    EXPECT_TRUE(identical(traceScene(scene, env, 4, one, mesh).image,
                          traceScene(scene, env, 4, two, mesh).image));
}

// Passes of at least 8 spp cast a pixel's mesh camera rays as 8-wide Embree packets
// (tracer.cpp); smaller passes cast them one by one. Both must give the same bits end to end,
// or an image would depend on how its samples were split into passes. Glass (paths that
// refract, reflect inside and are shadowed by the object itself) and a plastic shader ball
// (self-occlusion, silhouettes where the packet's rays hit and miss).
TEST(Determinism, MeshPacketsAndLonePathsAreBitIdentical) {
    Image env = sunSkyEnvironment();
    trace::TraceOptions options;
    options.threads = 2;
    options.seed = 5;
    Material glass = shading::makeDefaultMaterial();
    glass.transmission = 1.0f;
    glass.roughness = 0.1f;
    Material plastic = shading::makeDefaultMaterial();
    plastic.roughness = 0.35f;
    struct Case {
        std::shared_ptr<const trace::TraceGeometry> geometry;
        Material material;
    };
    const Case cases[] = {{trace::TraceGeometry::makeMesh(uvSphereMesh(32, 16)), glass},
                          {trace::TraceGeometry::makeMesh(loadModel("shaderball")), plastic}};
    for (const Case& c : cases) {
        Scene scene = sphereScene(c.material, 20);
        trace::ProgressiveTracer packets(options), alone(options);
        packets.reset(scene, std::make_shared<trace::EnvironmentMap>(env), c.geometry);
        alone.reset(scene, std::make_shared<trace::EnvironmentMap>(env), c.geometry);
        packets.addSamples(8);                            // one pass: camera packets of 8
        for (int i = 0; i < 8; ++i) alone.addSamples(1);  // eight passes: ray by ray
        EXPECT_TRUE(identical(packets.image(), alone.image()));
    }
}

}  // namespace
}  // namespace pbr::test
