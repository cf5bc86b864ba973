// The built-in sphere's ray-cast impostor (Renderer::setSphere) against the same sphere as a
// mesh (its glTF UV sphere, loaded by file path): the same image up to the mesh's facets, edges
// antialiased by 4x MSAA, the background filling exactly what the sphere leaves uncovered, and
// the hull's fallbacks (eye near or inside the sphere, an off-centre target, no MSAA); each
// pixel's coverage against the shared hit test of its sample rays; the hull and the
// background's hole against the pixels they must (or may) hold.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/camera.h"
#include "core/shading.h"
#include "gl/gl_objects.h"
#include "raster/sphere_impostor.h"
#include "raster_test_util.h"

namespace pbr::test {
namespace {

// The shipped UV sphere (assets/models/sphere.gltf) by its model name.
constexpr const char* kUvSphereModel = "sphere-mesh";

struct Pair {
    Image impostor, mesh;
};

Pair renderBoth(const Scene& scene, const raster::RenderSettings& settings = {}) {
    RasterFixture f(scene.environment, "sphere");
    Pair p;
    p.impostor = f.renderer->render(scene, settings);
    f.renderer->loadModel(kUvSphereModel);
    p.mesh = f.renderer->render(scene, settings);
    return p;
}

// The impostor's camera ray through GL window position p (y up).
glm::vec3 windowRay(const raster::SphereImpostor& s, glm::vec2 p) {
    return glm::normalize(s.rayBase + p.x * s.rayDx + p.y * s.rayDy);
}

// Whether window point p is inside the convex polygon `loop` (either winding) by more than
// `margin` pixels (a point within `margin` of an edge may go either way under the rasterizer's
// rules; a negative margin admits those).
bool insideConvexPolygon(glm::vec2 p, const glm::vec2* loop, int n, float margin) {
    bool counterClockwise = true, clockwise = true;
    for (int i = 0; i < n; ++i) {
        const glm::vec2 from = loop[i], e = loop[(i + 1) % n] - from;
        // Distance of p from edge i's line, positive on its left.
        const float left = (e.x * (p.y - from.y) - e.y * (p.x - from.x)) / glm::length(e);
        counterClockwise &= left > margin;
        clockwise &= -left > margin;
    }
    return counterClockwise || clockwise;
}

glm::vec2 ndcToWindow(glm::vec2 ndc, int w, int h) {
    return glm::vec2((ndc.x + 1.0f) * 0.5f * static_cast<float>(w),
                     (ndc.y + 1.0f) * 0.5f * static_cast<float>(h));
}

// An orbit view of the unit sphere for the impostor's geometric tests, with the renderer's own
// depth planes (the hull's and the hole's fallbacks test the near one).
struct View {
    int w, h;
    float distance, azimuth, elevation;
    glm::vec3 target;

    CameraFrame frame() const {
        OrbitCamera camera;
        camera.distance = distance;
        camera.azimuthDeg = azimuth;
        camera.elevationDeg = elevation;
        camera.target = target;
        return cameraFrame(camera, w, h);
    }
    glm::mat4 viewProjection(const CameraFrame& f) const {
        const DepthRange depth = depthRange(f, glm::vec3(0.0f), 1.0f);
        return projectionMatrix(f, depth.zNear, depth.zFar) * viewMatrix(f);
    }
};

int partialPixels(const Image& image) {
    int n = 0;
    for (const glm::vec4& p : image.pixels) n += (p.a > 0.0f && p.a < 1.0f) ? 1 : 0;
    return n;
}

// The analytic sphere and its UV mesh shade alike: the same frame convention (an anisotropic
// lobe turns with the tangent) and the same shading code. Measured relMAE (impostor against
// mesh, 128x128, studio): red_plastic 0.0034, brushed_steel 0.0044; coverage ratio 1.00023 (the
// mesh's silhouette is an inscribed polygon). The limits are 2x those; the impostor's tangent
// turned by 90 degrees measured brushed_steel 0.90.
TEST(SphereImpostor, MatchesTheUvSphereMesh) {
    const struct {
        const char* preset;
        double limit;
    } cases[] = {{"red_plastic", 0.007}, {"brushed_steel", 0.009}};
    for (const auto& c : cases) {
        Scene scene = canonicalScene(c.preset, "studio", 128);
        Pair p = renderBoth(scene);
        double relMae = relativeMae(p.impostor, p.mesh);
        double coverage = coverageSum(p.impostor) / coverageSum(p.mesh);
        std::printf("%s: relMAE impostor vs mesh %.4f, coverage ratio %.5f\n", c.preset, relMae,
                    coverage);
        EXPECT_LT(relMae, c.limit) << c.preset;
        EXPECT_NEAR(coverage, 1.0, 0.001) << c.preset;
    }
}

// Edges are antialiased: silhouette pixels take the fraction of their 4 samples the sphere
// covers, about as many pixels as along the mesh's edge (measured: 264 impostor, 262 mesh); and
// the pixels that both leave uncovered (5472 of 16384; the disc is 10771) are the background
// composite's alone: the impostor leaves their coverage 0. They differ from the
// mesh render's by float rounding only (measured 1.75e-5 relative at most: the depth planes,
// from the exact radius 1 instead of the mesh's bounding sqrt(3), change the background's
// inverse matrix), where a sample shaded by the sphere would differ by its whole radiance.
TEST(SphereImpostor, EdgesAreAntialiasedAndTheBackgroundFillsTheRest) {
    Scene scene = canonicalScene("red_plastic", "studio", 128);
    Pair p = renderBoth(scene);
    int impostorEdge = partialPixels(p.impostor), meshEdge = partialPixels(p.mesh);
    std::printf("partially covered pixels: impostor %d, mesh %d\n", impostorEdge, meshEdge);
    EXPECT_GT(impostorEdge, 200);
    EXPECT_NEAR(impostorEdge, meshEdge, 0.1 * meshEdge);
    int background = 0;
    float worst = 0.0f;
    for (size_t k = 0; k < p.impostor.pixels.size(); ++k) {
        const glm::vec4 a = p.impostor.pixels[k], b = p.mesh.pixels[k];
        // 4 samples per pixel: coverage is a multiple of 1/4.
        EXPECT_FLOAT_EQ(a.a * 4.0f, std::round(a.a * 4.0f)) << "pixel " << k;
        if (a.a == 0.0f && b.a == 0.0f) {
            ++background;
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(a[c] - b[c]) / std::max(b[c], 1e-6f));
        }
    }
    std::printf("background pixels %d, largest relative difference %.3g\n", background,
                static_cast<double>(worst));
    EXPECT_GT(background, 5000);
    EXPECT_LT(worst, 1e-4f);
}

// Transparent background: (0, 0, 0, 0) outside the silhouette, alpha = coverage at the edge.
TEST(SphereImpostor, TransparentBackgroundIsZeroOutside) {
    Scene scene = canonicalScene("red_plastic", "studio", 64);
    scene.view.background.kind = BackgroundKind::Transparent;
    RasterFixture f("studio", "sphere");
    Image image = f.renderer->render(scene);
    EXPECT_EQ(image.at(0, 0), glm::vec4(0.0f));
    EXPECT_EQ(image.at(63, 63), glm::vec4(0.0f));
    EXPECT_FLOAT_EQ(image.at(32, 32).a, 1.0f);
    EXPECT_GT(image.at(32, 32).r, 0.0f);
}

// Without MSAA each pixel is its centre's ray: covered or not (an uncovered fragment of the hull
// is discarded). The disc's area stays within 0.3% of the
// analytic 10771 pixels (measured 10764; a pixel more of radius is 3.4%).
TEST(SphereImpostor, WithoutMsaaCoverageIsThePixelCentresRay) {
    Scene scene = canonicalScene("red_plastic", "studio", 128);
    RasterFixture f("studio", "sphere");
    raster::RenderSettings settings;
    settings.msaaSamples = 1;
    Image image = f.renderer->render(scene, settings);
    int covered = 0;
    for (const glm::vec4& p : image.pixels) {
        EXPECT_TRUE(p.a == 0.0f || p.a == 1.0f);
        covered += p.a == 1.0f ? 1 : 0;
    }
    double d = static_cast<double>(scene.camera.distance);
    double halfFov = 0.5 * static_cast<double>(glm::radians(scene.camera.fovYDeg));
    double radiusPx = std::tan(std::asin(1.0 / d)) / std::tan(halfFov) * 0.5 * 128.0;
    double analytic = M_PI * radiusPx * radiusPx;
    std::printf("1x coverage %d px, analytic %.1f\n", covered, analytic);
    EXPECT_NEAR(covered / analytic, 1.0, 0.003);
}

// The hull's cases: an off-centre target (the square in the silhouette plane projects to a
// general quadrilateral; coverage as the mesh's, measured ratio 1.00028), the eye just outside
// the sphere and inside it (the whole viewport: every pixel covered, finite radiance).
TEST(SphereImpostor, HullHoldsTheSilhouetteFromAnyEye) {
    Scene scene = canonicalScene("red_plastic", "studio", 64);
    scene.camera.target = glm::vec3(0.7f, -0.4f, 0.2f);
    scene.camera.azimuthDeg = 35.0f;
    scene.camera.elevationDeg = 20.0f;
    Pair p = renderBoth(scene);
    double ratio = coverageSum(p.impostor) / coverageSum(p.mesh);
    std::printf("off-centre target: coverage ratio impostor / mesh %.5f\n", ratio);
    EXPECT_NEAR(ratio, 1.0, 0.003);

    RasterFixture f("studio", "sphere");
    for (float distance : {1.02f, 0.5f}) {
        Scene near = canonicalScene("red_plastic", "studio", 32);
        near.camera.distance = distance;
        Image image = f.renderer->render(near);
        for (const glm::vec4& px : image.pixels) {
            ASSERT_EQ(px.a, 1.0f) << "distance " << distance;
            ASSERT_TRUE(std::isfinite(px.r) && std::isfinite(px.g) && std::isfinite(px.b));
        }
    }
}

// The impostor's affine camera rays (rayBase + x rayDx + y rayDy, GL window coordinates, y up)
// are the camera's primaryRayDirection with py = h - y, at pixel centres and corners, for a
// non-square view and an orbiting eye. Measured smallest cosine 0.99999976 (float rounding); the
// bound 1 - 1e-6 still fails for half a pixel's offset (~4 mrad here, cosine 1 - 8e-6).
TEST(SphereImpostor, CameraRaysAreTheCamerasPrimaryRays) {
    OrbitCamera camera;
    camera.azimuthDeg = 40.0f;
    camera.elevationDeg = -25.0f;
    camera.distance = 3.1f;
    camera.target = glm::vec3(0.2f, -0.1f, 0.3f);
    const int w = 96, h = 64;
    const CameraFrame frame = cameraFrame(camera, w, h);
    const raster::SphereImpostor s = raster::sphereImpostor(
        frame, projectionMatrix(frame, 0.1f, 100.0f) * viewMatrix(frame), w, h);
    float worst = 1.0f;
    for (float y : {0.0f, 0.5f, 17.5f, 63.5f, 64.0f})
        for (float x : {0.0f, 0.5f, 40.25f, 95.5f, 96.0f}) {
            glm::vec3 affine = glm::normalize(s.rayBase + x * s.rayDx + y * s.rayDy);
            glm::vec3 primary = primaryRayDirection(frame, x, float(h) - y, w, h);
            worst = std::min(worst, glm::dot(affine, primary));
            EXPECT_GT(glm::dot(affine, primary), 1.0f - 1e-6f) << x << ", " << y;
        }
    std::printf("smallest cosine between the impostor's and the camera's rays: %.9f\n",
                static_cast<double>(worst));
}

// The impostor writes the resolved pixel itself: alpha = the share of the multisampled target's
// samples whose rays hit (the shared sphereHit, as the tracer's primary rays), for every pixel,
// centred and off-centre views. Samples within 1e-5 of grazing (the discriminant, ~1e-6 of
// float rounding between GLSL and C++) could go either way; measured: no pixel differs, and
// none may.
TEST(SphereImpostor, CoverageIsTheShareOfSampleRaysThatHit) {
    RasterFixture f("studio", "sphere");
    gl::Renderbuffer colour = gl::createRenderbuffer();
    glNamedRenderbufferStorageMultisample(colour.id(), 4, GL_RGBA16F, 1, 1);
    gl::Framebuffer probe = gl::createFramebuffer();
    glNamedFramebufferRenderbuffer(probe.id(), GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour.id());
    glBindFramebuffer(GL_FRAMEBUFFER, probe.id());
    const raster::SamplePattern pattern = raster::boundSamplePattern();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ASSERT_EQ(pattern.count, 4);

    for (int view = 0; view < 2; ++view) {
        Scene scene = canonicalScene("red_plastic", "studio", 96);
        if (view == 1) {
            scene.camera.target = glm::vec3(0.5f, -0.3f, 0.2f);
            scene.camera.azimuthDeg = 35.0f;
            scene.camera.elevationDeg = 20.0f;
            scene.view.width = 80;
        }
        const int w = scene.view.width, h = scene.view.height;
        const Image image = f.renderer->render(scene);
        const CameraFrame frame = cameraFrame(scene.camera, w, h);
        const raster::SphereImpostor s = raster::sphereImpostor(
            frame, projectionMatrix(frame, 0.1f, 100.0f) * viewMatrix(frame), w, h);
        int partial = 0, ambiguous = 0, wrong = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                int hits = 0;
                bool grazing = false;
                for (int i = 0; i < pattern.count; ++i) {
                    glm::vec3 ray = windowRay(s, glm::vec2(x, y) + pattern.positions[i]);
                    hits += shading::sphereHit(frame.eye, ray) ? 1 : 0;
                    grazing |= std::abs(shading::sphereDiscriminant(frame.eye, ray)) < 1e-5f;
                }
                const float alpha = image.at(x, h - 1 - y).a;
                partial += hits > 0 && hits < pattern.count ? 1 : 0;
                if (alpha * static_cast<float>(pattern.count) == static_cast<float>(hits)) continue;
                if (grazing)
                    ++ambiguous;
                else
                    ++wrong;
            }
        std::printf("view %d: %d partly covered pixels, %d grazing ones differ, %d others\n", view,
                    partial, ambiguous, wrong);
        EXPECT_GT(partial, 50);  // measured 192 and 91
        EXPECT_EQ(wrong, 0) << "view " << view;
        EXPECT_EQ(ambiguous, 0) << "view " << view;
    }
}

// Where the background is not drawn (the hole of raster::backgroundCover) every point of the
// pixel sees the sphere, so its alpha is exactly 1 and the composite adds nothing; no pixel is in
// two of its triangles (the composite adds the background once); and the hull
// holds the centre of every pixel that has a covered point (a 5x5 grid over the pixel, corners
// included, stands for its samples). Pixel centres within 0.01 px of an edge are not judged.
// Measured at the default 1280x720 view: 328296 of the disc's 339496 whole pixels skipped.
TEST(SphereImpostor, BackgroundHoleAndHullFitTheSilhouette) {
    const View views[] = {{1280, 720, 4.2f, 0.0f, 0.0f, glm::vec3(0.0f)},
                          {128, 128, 4.2f, 30.0f, 15.0f, glm::vec3(0.0f)},
                          {96, 64, 3.1f, 40.0f, -25.0f, glm::vec3(0.2f, -0.1f, 0.3f)},
                          {128, 96, 4.2f, 0.0f, 0.0f, glm::vec3(1.6f, 0.0f, 0.0f)},
                          {64, 64, 1.3f, 10.0f, 70.0f, glm::vec3(0.0f)},
                          {64, 64, 60.0f, 0.0f, 0.0f, glm::vec3(0.0f)}};
    for (const View& v : views) {
        const CameraFrame frame = v.frame();
        const glm::mat4 viewProjection = v.viewProjection(frame);
        const raster::SphereImpostor s = raster::sphereImpostor(frame, viewProjection, v.w, v.h);
        const raster::BackgroundCover cover =
            raster::backgroundCover(frame, viewProjection, v.w, v.h);
        glm::vec2 hull[raster::SphereImpostor::kMaxHullCorners],
            coverWindow[raster::BackgroundCover::kMaxVertices];
        for (int i = 0; i < s.hullCornerCount; ++i)
            hull[i] = ndcToWindow(glm::vec2(s.hullCorners[i]) / s.hullCorners[i].w, v.w, v.h);
        for (int i = 0; i < cover.vertexCount; ++i)
            coverWindow[i] = ndcToWindow(cover.vertices[i], v.w, v.h);
        int skipped = 0, whole = 0, badHole = 0, badHull = 0, drawnTwice = 0;
        for (int y = 0; y < v.h; ++y)
            for (int x = 0; x < v.w; ++x) {
                const glm::vec2 corner(static_cast<float>(x), static_cast<float>(y));
                int hits = 0;
                for (int j = 0; j <= 4; ++j)
                    for (int i = 0; i <= 4; ++i) {
                        const glm::vec2 point = corner + 0.25f * glm::vec2(i, j);
                        hits += shading::sphereHit(frame.eye, windowRay(s, point)) ? 1 : 0;
                    }
                whole += hits == 25 ? 1 : 0;
                const glm::vec2 centre = corner + 0.5f;
                bool mayDraw = false;
                int drawnBy = 0;  // triangles that hold the centre 0.01 px inside their edges
                for (int t = 0; t + 2 < cover.vertexCount; t += 3) {
                    mayDraw |= insideConvexPolygon(centre, &coverWindow[t], 3, -0.01f);
                    drawnBy += insideConvexPolygon(centre, &coverWindow[t], 3, 0.01f) ? 1 : 0;
                }
                // The composite adds the background once: the triangles must not overlap.
                drawnTwice += drawnBy > 1 ? 1 : 0;
                if (!mayDraw) {
                    ++skipped;
                    badHole += hits < 25 ? 1 : 0;
                }
                const bool inHull = insideConvexPolygon(centre, hull, s.hullCornerCount, 0.01f);
                badHull += hits > 0 && !inHull ? 1 : 0;
            }
        std::printf("%dx%d at distance %.1f: %d of %d whole pixels skip the background\n", v.w, v.h,
                    static_cast<double>(v.distance), skipped, whole);
        EXPECT_EQ(badHole, 0) << v.w << "x" << v.h << " distance " << v.distance;
        EXPECT_EQ(badHull, 0) << v.w << "x" << v.h << " distance " << v.distance;
        EXPECT_EQ(drawnTwice, 0) << v.w << "x" << v.h << " distance " << v.distance;
        // The hole does its job where the sphere is large on the screen: measured 96.7% of the
        // whole pixels at 1280x720 and 94.1% at 128x128 (the 16-gon holds 97.4% of the disc,
        // less the 1.5 px erosion).
        if (v.distance == 4.2f) {
            EXPECT_GT(skipped, 0.9 * whole);
        }
    }
}

// sphere.frag's per-quad tests against every point of the quad's four pixels (a 9x9 grid over
// the quad, 0.25 px apart, corners included, standing for any sample pattern): a quad whose centre
// ray's discriminant is above quadHitDiscriminant (heading toward the centre) has every point hit,
// below quadMissDiscriminant none; the whole-viewport hull (an eye inside the sphere) keeps the
// per-sample test. The margins are 1e-4 of the radius, two orders above the float rounding of
// the tests (~1e-6): no point may disagree. Measured at the default 1280x720 view: 84368 of the
// 84520 quads whose points all hit skip the per-sample loop.
TEST(SphereImpostor, QuadTestsAgreeWithEverySampleOfTheQuad) {
    const View views[] = {{1280, 720, 4.2f, 0.0f, 0.0f, glm::vec3(0.0f)},
                          {96, 64, 3.1f, 40.0f, -25.0f, glm::vec3(0.2f, -0.1f, 0.3f)},
                          {128, 96, 4.2f, 0.0f, 0.0f, glm::vec3(1.6f, 0.0f, 0.0f)},
                          {64, 64, 1.3f, 10.0f, 70.0f, glm::vec3(0.0f)},
                          {64, 64, 60.0f, 0.0f, 0.0f, glm::vec3(0.0f)},
                          {64, 64, 0.5f, 0.0f, 0.0f, glm::vec3(0.0f)}};
    for (const View& v : views) {
        const CameraFrame frame = v.frame();
        const glm::mat4 viewProjection = v.viewProjection(frame);
        const raster::SphereImpostor s = raster::sphereImpostor(frame, viewProjection, v.w, v.h);
        if (s.fullViewport) {
            EXPECT_GT(s.quadHitDiscriminant, 1.0f) << "distance " << v.distance;
        }
        int whole = 0, skipped = 0, badHit = 0, badMiss = 0;
        for (int y = 0; y + 1 < v.h; y += 2)
            for (int x = 0; x + 1 < v.w; x += 2) {
                const glm::vec2 corner(static_cast<float>(x), static_cast<float>(y));
                const glm::vec3 centreRay = windowRay(s, corner + 1.0f);
                const float discriminant = shading::sphereDiscriminant(frame.eye, centreRay);
                const bool covered =
                    discriminant > s.quadHitDiscriminant && glm::dot(frame.eye, centreRay) < 0.0f;
                const bool missed = discriminant < s.quadMissDiscriminant;
                int hits = 0;
                for (int j = 0; j <= 8; ++j)
                    for (int i = 0; i <= 8; ++i)
                        hits += shading::sphereHit(frame.eye,
                                                   windowRay(s, corner + 0.25f * glm::vec2(i, j)))
                                    ? 1
                                    : 0;
                whole += hits == 81 ? 1 : 0;
                skipped += covered ? 1 : 0;
                badHit += covered && hits < 81 ? 1 : 0;
                badMiss += missed && hits > 0 ? 1 : 0;
            }
        std::printf("%dx%d at distance %.1f: %d of %d whole quads skip the per-sample test\n", v.w,
                    v.h, static_cast<double>(v.distance), skipped, whole);
        EXPECT_EQ(badHit, 0) << v.w << "x" << v.h << " distance " << v.distance;
        EXPECT_EQ(badMiss, 0) << v.w << "x" << v.h << " distance " << v.distance;
        if (v.distance == 4.2f && v.target == glm::vec3(0.0f)) {
            EXPECT_GT(skipped, 0.9 * whole);
        }
    }
}

// The depth planes hold the whole bounding sphere, measured along the view direction: with the
// target off the sphere's centre its nearest point is nearer than |centre - eye| - radius (the
// earlier planes put the near plane at 4.15 here, cutting a closed mesh whose back faces were
// culled). Points on the sphere every 2 degrees; the planes may be loose by the 1% margin only.
TEST(DepthRange, HoldsTheBoundingSphereFromAnOffCentreTarget) {
    for (const glm::vec3 target :
         {glm::vec3(0.0f), glm::vec3(3.0f, 0.0f, 0.0f), glm::vec3(0.0f, 2.0f, 1.0f)}) {
        OrbitCamera camera;
        camera.distance = 4.2f;
        camera.azimuthDeg = 20.0f;
        camera.target = target;
        const CameraFrame frame = cameraFrame(camera, 64, 64);
        const DepthRange range = depthRange(frame, glm::vec3(0.0f), 1.0f);
        float nearest = 1e30f, farthest = -1e30f;
        for (int i = 0; i <= 90; ++i)
            for (int j = 0; j < 180; ++j) {
                const float theta = glm::radians(2.0f * static_cast<float>(i));
                const float phi = glm::radians(2.0f * static_cast<float>(j));
                const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                                  std::sin(theta) * std::sin(phi));
                const float depth = glm::dot(p - frame.eye, frame.forward);
                nearest = std::min(nearest, depth);
                farthest = std::max(farthest, depth);
            }
        EXPECT_TRUE(range.wholeInFront);
        EXPECT_LE(range.zNear, nearest);
        EXPECT_GE(range.zFar, farthest);
        EXPECT_GT(range.zNear, nearest - 0.011f);
        EXPECT_LT(range.zFar, farthest + 0.011f);
    }
}

}  // namespace
}  // namespace pbr::test
