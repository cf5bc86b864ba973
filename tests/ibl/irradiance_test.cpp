// The diffuse irradiance the renderer uses (GPU cube, irradiance.frag) and the SH9 export, both
// against a brute-force CPU integral over every texel of the environment.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "core/shading.h"
#include "gl/context.h"
#include "ibl/environment_maps.h"
#include "ibl/irradiance_sh.h"
#include "ibl/readback.h"
#include "image/environment.h"

namespace pbr::test {
namespace {

// Calls visit(d, c, L dOmega) for every texel of the equirect whose direction d lies above the
// plane of n (c = n.d > 0): the exact texel sums the brute-force references below are made of.
template <class Visit>
void forEachTexelAbove(const Image& env, glm::vec3 n, Visit visit) {
    for (int y = 0; y < env.height; ++y) {
        float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(env.height);
        double dOmega = static_cast<double>(shading::equirectSolidAngleDensity(v)) /
                        (static_cast<double>(env.width) * env.height);
        for (int x = 0; x < env.width; ++x) {
            float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(env.width);
            glm::vec3 d = shading::equirectDirectionFromUv(glm::vec2(u, v));
            double c = static_cast<double>(glm::dot(n, d));
            if (c > 0.0) visit(d, c, glm::dvec3(glm::vec3(env.at(x, y))) * dOmega);
        }
    }
}

// E(n) / pi = (1 / pi) sum L(w) max(n.w, 0) dOmega over the equirect's texels.
glm::vec3 bruteForceIrradiance(const Image& env, glm::vec3 n) {
    glm::dvec3 sum(0.0);
    forEachTexelAbove(env, n, [&](glm::vec3, double c, glm::dvec3 flux) { sum += flux * c; });
    return glm::vec3(sum / M_PI);
}

// Face centres of a cube map: +X -X +Y -Y +Z -Z.
const glm::vec3 kFaceNormals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                   {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

glm::vec4 faceCentre(const Image& face) {
    // The four texels around the centre of an even-sized face.
    int h = face.width / 2;
    return 0.25f * (face.at(h - 1, h - 1) + face.at(h, h - 1) + face.at(h - 1, h) + face.at(h, h));
}

float relativeError(glm::vec3 a, glm::vec3 b) {
    return glm::length(a - b) / std::max(glm::length(b), 1e-6f);
}

// Texel-by-texel difference of a fast map against an exact one: the mean relative difference
// (sum |f - e| / sum |e|) and the worst texel's relativeError.
struct MapDifference {
    double diff = 0.0, total = 0.0;
    float worst = 0.0f;
    void add(glm::vec3 f, glm::vec3 e) {
        diff += double(glm::length(f - e));
        total += double(glm::length(e));
        worst = std::max(worst, relativeError(f, e));
    }
    double mean() const { return diff / total; }
};

TEST(Irradiance, GpuCubeMatchesBruteForce) {
    for (const char* name : {"studio", "outdoor"}) {
        Image env = loadEnvironment(name);
        auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
        ibl::IblBaker baker;
        ibl::IblSettings settings;
        ibl::EnvironmentMaps maps = baker.bake(env, settings);
        float worst = 0.0f;
        for (int face = 0; face < 6; ++face) {
            glm::vec3 gpu(faceCentre(ibl::readCubeFace(maps.irradiance.id(), face, 0)));
            glm::vec3 ref = bruteForceIrradiance(env, kFaceNormals[face]);
            float e = relativeError(gpu, ref);
            std::printf("%s face %d gpu %.4f %.4f %.4f ref %.4f %.4f %.4f rel %.4f\n", name, face,
                        double(gpu.x), double(gpu.y), double(gpu.z), double(ref.x), double(ref.y),
                        double(ref.z), double(e));
            worst = std::max(worst, e);
        }
        // Measured worst: 0.0105 (studio's dark -Y face: the 32^2 source mip spreads its lights
        // by up to 3.6 degrees, and the cube holds half floats; 0.034 with 16^2 faces, whose
        // centre texels lie further from the face's centre); Monte Carlo with 256 samples was
        // off by 0.70 here.
        EXPECT_LT(worst, 0.02f) << name;
    }
}

// The diffuse moments per pi over the equirect's texels, of the luminance (irradiance.frag): the
// vectors M0, M_F and the horizon-weighted irradiance E_F.
struct Moments {
    glm::dvec3 moment{0.0}, horizonMoment{0.0};
    double horizon = 0.0;
};
Moments bruteForceMoments(const Image& env, glm::vec3 n) {
    Moments m;
    forEachTexelAbove(env, n, [&](glm::vec3 d, double c, glm::dvec3 flux) {
        glm::dvec3 radiance = flux * (c / M_PI);
        double fl = std::pow(1.0 - c, 5.0);
        // The shared Rec. 709 weights, in float (the bake sums half-float texels).
        double lum = static_cast<double>(shading::luminance(glm::vec3(radiance)));
        m.horizon += lum * fl;
        m.moment += lum * glm::dvec3(d);
        m.horizonMoment += lum * fl * glm::dvec3(d);
    });
    return m;
}

// The moment cubes against the brute force, relative to the irradiance's luminance at the same
// normal (the scale the raster's sum weighs them by; |M| <= E).
TEST(Irradiance, DiffuseMomentsMatchBruteForce) {
    for (const char* name : {"studio", "outdoor"}) {
        Image env = loadEnvironment(name);
        auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
        ibl::IblBaker baker;
        ibl::EnvironmentMaps maps = baker.bake(env);
        float worstHorizon = 0.0f, worstMoment = 0.0f, worstHorizonMoment = 0.0f;
        for (int face = 0; face < 6; ++face) {
            glm::vec3 e0 = bruteForceIrradiance(env, kFaceNormals[face]);
            float scale = std::max(shading::luminance(e0), 1e-6f);
            Moments ref = bruteForceMoments(env, kFaceNormals[face]);
            glm::vec4 m0 = faceCentre(ibl::readCubeFace(maps.diffuseMoments[0].id(), face, 0));
            glm::vec4 mF = faceCentre(ibl::readCubeFace(maps.diffuseMoments[1].id(), face, 0));
            float eHorizon = std::abs(m0.w - static_cast<float>(ref.horizon)) / scale;
            float eMoment = glm::length(glm::vec3(m0) - glm::vec3(ref.moment)) / scale;
            float eHorizonMoment =
                glm::length(glm::vec3(mF) - glm::vec3(ref.horizonMoment)) / scale;
            std::printf(
                "%s face %d E_F %.4f ref %.4f err %.4f | M0 %.4f %.4f %.4f ref %.4f %.4f "
                "%.4f err %.4f | M_F err %.4f\n",
                name, face, double(m0.w), ref.horizon, double(eHorizon), double(m0.x), double(m0.y),
                double(m0.z), ref.moment.x, ref.moment.y, ref.moment.z, double(eMoment),
                double(eHorizonMoment));
            worstHorizon = std::max(worstHorizon, eHorizon);
            worstMoment = std::max(worstMoment, eMoment);
            worstHorizonMoment = std::max(worstHorizonMoment, eHorizonMoment);
        }
        // Measured worst (per E0's luminance, studio; outdoor 0.001/0.002/0.001): E_F 0.021,
        // M0 0.013, M_F 0.021 (0.067/0.039/0.067 with 16^2 faces), at the faces whose horizon
        // studio's small lights sit near: the 32^2 source mip moves a light by up to 1.8
        // degrees, and (1 - NoL)^5 weighs the horizon most. A missing map or a vector in the
        // wrong frame is off by about the moment itself (E_F 0.1-0.3 of E0 on those faces, M0
        // 0.5-1.2, M_F 0.05-0.3).
        EXPECT_LT(worstHorizon, 0.04f) << name;
        EXPECT_LT(worstMoment, 0.025f) << name;
        EXPECT_LT(worstHorizonMoment, 0.04f) << name;
    }
}

// The prefiltered level's target (Karis 2013 eq. 4 with V = N = R): the NoL-weighted mean of
// L over the GGX lobe, sum L D(h) NoL dOmega / sum D(h) NoL dOmega, h = normalize(N + l).
glm::vec3 bruteForcePrefiltered(const Image& env, glm::vec3 n, float perceptualRoughness) {
    float alpha = std::max(perceptualRoughness * perceptualRoughness, shading::GGX_ALPHA_MIN);
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    for (int y = 0; y < env.height; ++y) {
        float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(env.height);
        double dOmega = static_cast<double>(shading::equirectSolidAngleDensity(v));
        for (int x = 0; x < env.width; ++x) {
            float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(env.width);
            glm::vec3 l = shading::equirectDirectionFromUv(glm::vec2(u, v));
            float NoL = glm::dot(n, l);
            if (NoL <= 0.0f) continue;
            float NoH = glm::dot(n, glm::normalize(n + l));
            double w = static_cast<double>(shading::D_GGX(NoH, alpha) * NoL) * dOmega;
            sum += glm::dvec3(glm::vec3(env.at(x, y))) * w;
            weight += w;
        }
    }
    return glm::vec3(sum / weight);
}

// Direction of texel (i, j) of a cube face of size n (OpenGL 4.5 table 8.19, as cube_face.glsl).
glm::vec3 texelDirection(int face, int i, int j, int n) {
    float a = 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n) - 1.0f;
    float b = 2.0f * (static_cast<float>(j) + 0.5f) / static_cast<float>(n) - 1.0f;
    const glm::vec3 d[6] = {{1, -b, -a}, {-1, -b, a}, {a, 1, b},
                            {a, -1, -b}, {a, -b, 1},  {-a, -b, -1}};
    return glm::normalize(d[face]);
}

TEST(Prefilter, RoughLevelsMatchBruteForce) {
    Image env = loadEnvironment("studio");
    auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
    ibl::IblBaker baker;
    ibl::EnvironmentMaps maps = baker.bake(env);
    float worst = 0.0f;
    ibl::IblSettings settings;
    for (int level = 1; level < maps.prefilterLevels; ++level) {
        float roughness = ibl::prefilterLevelRoughness(level, maps.prefilterLevels);
        // The window-quadrature level (roughness 0.04 < prefilterExactRoughness) is printed, not
        // held: the brute force's equirect texels (0.35 degrees) do not resolve its lobe.
        bool exact = roughness >= settings.prefilterExactRoughness;
        for (int face = 0; face < 6; ++face) {
            Image texels = ibl::readCubeFace(maps.prefiltered.id(), face, level);
            int h = texels.width / 2;
            glm::vec3 gpu(texels.at(h, h));
            glm::vec3 ref =
                bruteForcePrefiltered(env, texelDirection(face, h, h, texels.width), roughness);
            float e = relativeError(gpu, ref);
            std::printf("level %d (roughness %.2f) face %d gpu %.4f ref %.4f rel %.4f\n", level,
                        double(roughness), face, double(gpu.y), double(ref.y), double(e));
            if (exact) worst = std::max(worst, e);
        }
    }
    // Exactly summed levels: measured worst 0.055 (a dark texel at roughness 0.16, whose ~3
    // degree lobe is as wide as the 32^2 source mip's texels); 0.025 from roughness 0.36 up.
    EXPECT_LT(worst, 0.08f);
}

// Level 2's hierarchical tail (prefilter.frag) against the same tail summed over every texel
// of the 32^2 table, texel by texel over all six faces of both shipped maps.
TEST(Prefilter, HierarchicalTailMatchesTheFullSum) {
    auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
    ibl::IblBaker baker;
    ibl::IblSettings full;
    full.hierarchicalTail = false;
    const int level = 2;
    for (const char* name : {"studio", "outdoor"}) {
        Image env = loadEnvironment(name);
        ibl::EnvironmentMaps a = baker.bake(env);
        ibl::EnvironmentMaps b = baker.bake(env, full);
        ASSERT_LT(ibl::IblSettings{}.prefilterTailRoughness,
                  ibl::prefilterLevelRoughness(level, a.prefilterLevels));
        for (int face = 0; face < 6; ++face) {
            Image fast = ibl::readCubeFace(a.prefiltered.id(), face, level);
            Image exact = ibl::readCubeFace(b.prefiltered.id(), face, level);
            MapDifference d;
            for (int y = 0; y < exact.height; ++y)
                for (int x = 0; x < exact.width; ++x)
                    d.add(glm::vec3(fast.at(x, y)), glm::vec3(exact.at(x, y)));
            double mean = d.mean();
            float worst = d.worst;
            std::printf("%s face %d: mean relative difference %.2e, worst texel %.2e\n", name, face,
                        mean, double(worst));
            // Measured worst: mean 1.9e-3 (studio +Z, the dark side of its lights), texel 7.1e-3
            // (studio +Z); the other faces' means are 3e-5 to 5e-4 (half-float rounding is
            // ~5e-4 per texel). Twice the measured worst.
            EXPECT_LT(mean, 4e-3);
            EXPECT_LT(worst, 0.015f);
        }
    }
}

// The irradiance and moment cubes from the coarse table's sum (irradiance.frag's addCoarseSum)
// against the sum over every texel of the 32^2 table, texel by texel over all six faces of both
// shipped maps. The moments are compared relative to the irradiance's luminance at the same
// texel, the scale the raster weighs them by.
TEST(Irradiance, CoarseSumMatchesTheFullSum) {
    auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
    ibl::IblBaker baker;
    ibl::IblSettings full;
    full.hierarchicalIrradiance = false;
    ASSERT_TRUE(ibl::IblSettings{}.hierarchicalIrradiance);
    for (const char* name : {"studio", "outdoor"}) {
        Image env = loadEnvironment(name);
        ibl::EnvironmentMaps a = baker.bake(env);
        ibl::EnvironmentMaps b = baker.bake(env, full);
        MapDifference d;
        float worstMoment = 0.0f;
        for (int face = 0; face < 6; ++face) {
            Image fast = ibl::readCubeFace(a.irradiance.id(), face, 0);
            Image exact = ibl::readCubeFace(b.irradiance.id(), face, 0);
            Image fastM0 = ibl::readCubeFace(a.diffuseMoments[0].id(), face, 0);
            Image exactM0 = ibl::readCubeFace(b.diffuseMoments[0].id(), face, 0);
            Image fastMF = ibl::readCubeFace(a.diffuseMoments[1].id(), face, 0);
            Image exactMF = ibl::readCubeFace(b.diffuseMoments[1].id(), face, 0);
            for (int y = 0; y < exact.height; ++y)
                for (int x = 0; x < exact.width; ++x) {
                    glm::vec3 e(exact.at(x, y));
                    d.add(glm::vec3(fast.at(x, y)), e);
                    float scale = std::max(shading::luminance(e), 1e-6f);
                    float m = std::max(
                        glm::length(fastM0.at(x, y) - exactM0.at(x, y)),
                        glm::length(glm::vec3(fastMF.at(x, y)) - glm::vec3(exactMF.at(x, y))));
                    worstMoment = std::max(worstMoment, m / scale);
                }
        }
        double mean = d.mean();
        float worst = d.worst;
        std::printf(
            "%s: irradiance mean relative difference %.2e, worst texel %.2e; moments' worst "
            "%.2e\n",
            name, mean, double(worst), double(worstMoment));
        // Measured: studio mean 4.9e-4, worst texel 2.5e-3, moments 6.8e-3; outdoor 6.1e-4,
        // 1.3e-3, 1.6e-3 (half-float rounding is ~5e-4 per texel). Twice the measured worst.
        EXPECT_LT(mean, 1e-3) << name;
        EXPECT_LT(worst, 5e-3f) << name;
        EXPECT_LT(worstMoment, 0.014f) << name;
    }
}

TEST(Irradiance, ShOfFurnaceIsOne) {
    Image env = loadEnvironment("furnace");
    ibl::ShCoefficients sh = ibl::computeIrradianceSh(env);
    for (glm::vec3 n : kFaceNormals) {
        glm::vec3 e = ibl::irradianceFromSh(sh, n);
        // Midpoint quadrature of sin(theta) over the 64x32 map: measured 1.5e-4.
        EXPECT_NEAR(e.x, 1.0f, 1e-3f);
    }
}

}  // namespace
}  // namespace pbr::test
