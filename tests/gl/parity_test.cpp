// Parity, the proof that shaders/shared/ is one source: the shared BSDF (eval and pdf), the DFG
// integrand, the Kulla-Conty table lookup, both tone mappers, the sRGB encode and the equirect
// mapping are evaluated for 256 x 256 = 65536 random inputs in a fragment shader under OSMesa
// into float32 targets, and in C++ (src/core/shading.h) on the same inputs.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "float_pass.h"

#include "core/rng.h"
#include "core/shading.h"
#include "gl/context.h"
#include "gl/gl_objects.h"
#include "gl/program.h"
#include "ibl/ms_texture.h"

namespace pbr::shading {
#include "ibl/lut_integrands.glsl"
}  // namespace pbr::shading

namespace pbr::test {
namespace {

constexpr int kSize = 256;

struct Inputs {
    std::vector<glm::vec4> texture[6];
};

glm::vec3 randomDirection(Pcg32& rng) {
    float z = 2.0f * rng.nextFloat() - 1.0f;
    float phi = 2.0f * shading::PI * rng.nextFloat();
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
}

Inputs makeInputs() {
    Inputs in;
    for (auto& t : in.texture) t.resize(kSize * kSize);
    Pcg32 rng(hashSeed(2026, 3));
    for (size_t k = 0; k < in.texture[0].size(); ++k) {
        glm::vec3 wo = randomDirection(rng), wi = randomDirection(rng);
        // Three in four pairs in the upper hemisphere, where the reflection lobes live.
        if ((k & 3u) != 0) {
            wo.z = std::abs(wo.z);
            wi.z = std::abs(wi.z);
        }
        auto u = [&] { return rng.nextFloat(); };
        // Transmission on a quarter of the inputs only, so the opaque lobes are well covered.
        float transmission = (k % 4 == 1) ? u() : 0.0f;
        in.texture[0][k] = glm::vec4(wo, u());
        in.texture[1][k] = glm::vec4(wi, u() < 0.3f ? 1.0f : u());
        in.texture[2][k] = glm::vec4(u(), u(), u(), u());
        in.texture[3][k] = glm::vec4(u(), u(), u(), u());
        in.texture[4][k] = glm::vec4(u(), u(), transmission, 1.0f + 2.0f * u());
        // HDR colours over 0 .. 16 for the tone mappers, and an sRGB input in [0, 1].
        in.texture[5][k] = glm::vec4(16.0f * u() * u(), 16.0f * u() * u(), 16.0f * u() * u(), u());
    }
    return in;
}

struct Outputs {
    std::vector<glm::vec4> target[4];
};

// The same inputs with wo and wi turned by ~1e-6 rad (a few float ulps, as much as the two
// compilers' normalisations and trigonometry differ): the outputs' own sensitivity.
Inputs perturb(const Inputs& in, uint64_t seed) {
    Inputs out = in;
    Pcg32 rng(hashSeed(seed));
    for (size_t k = 0; k < in.texture[0].size(); ++k)
        for (int t = 0; t < 2; ++t) {
            glm::vec3 w(in.texture[t][k]);
            glm::vec3 turned = glm::normalize(w + 1e-6f * randomDirection(rng));
            out.texture[t][k] = glm::vec4(turned, in.texture[t][k].w);
        }
    return out;
}

// D_GGX = a^2 / (pi (1 + NoH^2 (a^2 - 1))^2) (microfacet.glsl) loses precision to cancellation
// when NoH -> 1 at small alpha: a float NoH carries an absolute rounding error of a few 2^-24,
// which the squared denominator turns into a relative error of 2 * 2 NoH dNoH (1 - a^2) / den.
// That is the shared formula's conditioning, the same on both sides, so it is part of the bound
// (4 ulps of NoH, for the dot product and the normalisations before it); away from the mirror
// peak of roughness < 0.1 it is < 1e-5.
double ggxRoundingBound(const Inputs& in, size_t k) {
    glm::dvec3 wo(glm::vec3(in.texture[0][k])), wi(glm::vec3(in.texture[1][k]));
    glm::dvec3 h = wo + wi;
    if (glm::dot(h, h) < 1e-12) return 0.0;
    double NoH = std::abs(glm::normalize(h).z);
    double roughness = in.texture[0][k].w;
    double aspect = std::sqrt(1.0 - 0.9 * static_cast<double>(in.texture[3][k].w));
    double alpha = std::max(roughness * roughness * aspect, 1e-4);
    double a2 = alpha * alpha;
    double den = 1.0 + NoH * NoH * (a2 - 1.0);
    double dNoH = 4.0 * 0x1p-24;
    return 4.0 * NoH * dNoH * (1.0 - a2) / std::max(den, 1e-30);
}

Outputs evaluateCpu(const Inputs& in) {
    using namespace shading;
    Outputs out;
    for (auto& t : out.target) t.resize(kSize * kSize);
    for (size_t k = 0; k < out.target[0].size(); ++k) {
        vec4 a = in.texture[0][k], b = in.texture[1][k], c = in.texture[2][k], d = in.texture[3][k],
             e = in.texture[4][k], f = in.texture[5][k];
        Material m = makeDefaultMaterial();
        m.roughness = a.w;
        m.metallic = b.w;
        m.baseColor = vec3(c);
        m.subsurface = c.w;
        m.sheen = d.x;
        m.clearcoat = d.y;
        m.clearcoatGloss = d.z;
        m.anisotropic = d.w;
        m.specular = e.x;
        m.specularTint = e.y;
        m.transmission = e.z;
        m.ior = e.w;
        BsdfParams params = makeBsdfParams(m, true);
        vec3 wo(a), wi(b);
        out.target[0][k] = vec4(evalBsdf(params, wo, wi), pdfBsdf(params, wo, wi));
        vec2 uv = equirectUvFromDirection(wo);
        out.target[1][k] = vec4(tonemapAcesFitted(vec3(f)), uv.x);
        out.target[2][k] = vec4(tonemapPbrNeutral(vec3(f)), uv.y);
        vec2 dfg = integrateDfg(std::abs(wo.z), a.w, 8);
        out.target[3][k] =
            vec4(dfg.x, dfg.y, srgbEncode(saturate(f.w)), ggxEss(std::abs(wo.z), a.w));
    }
    return out;
}

Outputs evaluateGpu(const Inputs& in) {
    auto context = gl::createHeadlessContext(gl::Backend::OSMesa);
    gl::Program program(
        {{GL_VERTEX_SHADER, "ibl/fullscreen.vert"}, {GL_FRAGMENT_SHADER, PBR_TEST_PARITY_FRAG}});
    gl::Texture ms = ibl::uploadMsTable();
    std::vector<gl::Texture> inputs;
    program.use();
    for (int i = 0; i < 6; ++i) {
        inputs.push_back(uploadFloatTexture(in.texture[i], kSize));
        glBindTextureUnit(static_cast<GLuint>(i + 1), inputs.back().id());
        program.set(("uInput[" + std::to_string(i) + "]").c_str(), i + 1);
    }
    glBindTextureUnit(0, ms.id());
    program.set("uMsTable", 0);
    std::vector<std::vector<glm::vec4>> targets =
        drawToFloatTargets(kSize, 4, "the parity targets");
    Outputs out;
    for (int i = 0; i < 4; ++i) out.target[i] = std::move(targets[static_cast<size_t>(i)]);
    return out;
}

TEST(Parity, SharedSourcesAgreeOnGpuAndCpu) {
    Inputs in = makeInputs();
    Outputs cpu = evaluateCpu(in), gpu = evaluateGpu(in);
    const char* names[4][4] = {{"bsdf.r", "bsdf.g", "bsdf.b", "pdf"},
                               {"aces.r", "aces.g", "aces.b", "equirect.u"},
                               {"neutral.r", "neutral.g", "neutral.b", "equirect.v"},
                               {"dfg.A", "dfg.B", "srgbEncode", "ggxEss"}};
    Outputs moved[2] = {evaluateCpu(perturb(in, 1)), evaluateCpu(perturb(in, 2))};
    // Tolerance per value: 1e-4 relative (the bound), with magnitudes below the floor
    // 1e-4 compared absolutely (so 1e-8 there: the BSDF spans 1e-8 .. 1e5, and a relative
    // measure of a value that is zero up to rounding means nothing), plus twice the value's own
    // change under the 1e-6 rad perturbation. Without that last term the measured worst cases
    // were ill-conditioned inputs only: the dielectric near its half-vector singularity (2.2e-2);
    // with it, every output's worst ratio is printed below and must be <= 1. (The equirect u, v
    // are bit-identical since equirect.glsl's own polynomial atan2 replaced GLSL's atan and
    // acos, which llvmpipe ran 4.9e-5 off in v.)
    const double floor = 1e-4;
    int nonzero = 0;
    for (int t = 0; t < 4; ++t)
        for (int c = 0; c < 4; ++c) {
            double worst = 0.0, worstPlain = 0.0;
            int outliers = 0;
            size_t worstK = 0;
            for (size_t k = 0; k < cpu.target[t].size(); ++k) {
                double ref = cpu.target[t][k][c], got = gpu.target[t][k][c];
                if (ref != 0.0) ++nonzero;
                ASSERT_TRUE(std::isfinite(got)) << names[t][c] << " at " << k;
                double sensitivity =
                    std::max(std::abs(static_cast<double>(moved[0].target[t][k][c]) - ref),
                             std::abs(static_cast<double>(moved[1].target[t][k][c]) - ref));
                double diff = std::abs(got - ref);
                double tolerance = 1e-4 * std::max(std::abs(ref), floor) + 2.0 * sensitivity;
                if (t == 0) tolerance += std::abs(ref) * ggxRoundingBound(in, k);
                worstPlain = std::max(worstPlain, diff / std::max(std::abs(ref), floor));
                if (diff > tolerance) ++outliers;
                if (diff / tolerance > worst) {
                    worst = diff / tolerance;
                    worstK = k;
                }
            }
            std::printf(
                "%-11s max relative error %.3g; worst error/tolerance %.3g, %d outliers "
                "(input %zu: cpu %.7g gpu %.7g)\n",
                names[t][c], worstPlain, worst, outliers, worstK,
                static_cast<double>(cpu.target[t][worstK][c]),
                static_cast<double>(gpu.target[t][worstK][c]));
            // Every output, the BSDF included, within its bound (measured worst ratio 0.95, on
            // bsdf.g). The BSDF had 89 outliers (worst 2.2%, near-mirror metal under a grazing
            // light) while the Kulla-Conty table held E rather than 1 - E: energy.glsl says why.
            EXPECT_LE(worst, 1.0) << names[t][c];
            if (std::getenv("PARITY_DUMP") && worst > 1.0 && t == 0)
                for (int i = 0; i < 6; ++i)
                    std::printf("  input[%d] = %.9g %.9g %.9g %.9g\n", i,
                                static_cast<double>(in.texture[i][worstK].x),
                                static_cast<double>(in.texture[i][worstK].y),
                                static_cast<double>(in.texture[i][worstK].z),
                                static_cast<double>(in.texture[i][worstK].w));
        }
    // The inputs exercise the functions: most outputs are not zero.
    EXPECT_GT(nonzero, 8 * kSize * kSize);
}

}  // namespace
}  // namespace pbr::test
