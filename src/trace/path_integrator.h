// path_integrator.h — the radiance of one camera path: unidirectional path tracing with
// next-event estimation of the environment and BSDF sampling, combined by the power heuristic
// (Veach 1997, sec. 9.2; pbrt-v4 PathIntegrator::Li). Internal to src/trace: a template over
// the geometry so that no virtual call sits on the per-ray path.
//
// BSDF frame (the shared bsdf.glsl convention): +z = shading normal, +x = tangent. Opaque
// materials (transmission weight 0) flip the frame so that wo is on the upper side (two-sided
// surfaces, as the rasterizer shades them). Transmissive ones keep the outward normal: wo.z < 0
// means the path is inside the object.
//
// The MIS weights take the environment's texel-level density (EnvironmentMap::misDensityUv), the
// estimates the exact one (environment_map.h says why that is valid and cheaper).
#pragma once

#include <cmath>

#include "core/shading.h"
#include "trace/environment_map.h"
#include "trace/geometry.h"
#include "trace/path_sampler.h"
#include "trace/trace_options.h"

namespace pbr::trace {

struct PathResult {
    glm::vec3 radiance;
    bool hitGeometry;  // the primary ray hit the model (coverage)
};

// The environment in world space: the map turned by the scene's rotation (rotateY, equirect.glsl).
// rotateY is linear, so its matrix (columns = rotateY of the basis vectors) applies the same
// rotation without a cos and a sin per direction.
struct EnvironmentLight {
    const EnvironmentMap* map;
    glm::mat3 worldToMap;
    glm::mat3 mapToWorld;
    // An unrotated map (every scene's default) skips the matrices: a third of a background
    // pixel's lookup is otherwise the product with the identity.
    bool rotated;

    EnvironmentLight(const EnvironmentMap* environmentMap, float rotationRadians)
        : map(environmentMap),
          worldToMap(rotation(-rotationRadians)),
          mapToWorld(rotation(rotationRadians)),
          rotated(rotationRadians != 0.0f) {}
    static glm::mat3 rotation(float angle) {
        return glm::mat3(shading::rotateY(glm::vec3(1.0f, 0.0f, 0.0f), angle),
                         shading::rotateY(glm::vec3(0.0f, 1.0f, 0.0f), angle),
                         shading::rotateY(glm::vec3(0.0f, 0.0f, 1.0f), angle));
    }

    glm::vec3 toMap(glm::vec3 world) const { return rotated ? worldToMap * world : world; }
    glm::vec3 toWorld(glm::vec3 local) const { return rotated ? mapToWorld * local : local; }
    glm::vec3 radiance(glm::vec3 world) const { return map->lookup(toMap(world)); }
    // Radiance and MIS density (EnvironmentMap::misDensityUv) of one direction, sharing its
    // equirect coordinates.
    EnvironmentLookup radianceAndMisDensity(glm::vec3 world) const {
        return map->lookupWithMisDensity(toMap(world));
    }
    // The MIS density of a light sample (map frame, as sampleDirection returns it).
    float misDensity(const EnvironmentSample& s) const {
        return map->misDensityUv(s.uv, sinThetaOfDirection(s.direction));
    }
};

// Power heuristic with beta = 2 (Veach 1997, eq. 9.13) for one sample of each strategy.
inline float powerHeuristic(float pdfA, float pdfB) {
    float a = pdfA * pdfA;
    float b = pdfB * pdfB;
    return a + b > 0.0f ? a / (a + b) : 0.0f;
}

struct LocalFrame {
    glm::vec3 t, b, n;
    glm::vec3 toLocal(glm::vec3 v) const {
        return glm::vec3(glm::dot(v, t), glm::dot(v, b), glm::dot(v, n));
    }
    glm::vec3 toWorld(glm::vec3 v) const { return v.x * t + v.y * b + v.z * n; }
};

template <class Geometry>
struct PathIntegrator {
    const Geometry* geometry;
    EnvironmentLight environment;
    shading::BsdfParams bsdf;
    int maxDepth;
    Strategy strategy;

    bool opaque() const { return !(bsdf.transmissionWeight > 0.0f); }

    // A ray leaving the surface point toward `direction`, offset along the geometric normal to
    // the side it leaves through (so it cannot re-hit the surface it starts on).
    Ray spawn(const SurfaceFrame& f, glm::vec3 direction) const {
        float side = glm::dot(direction, f.geometricNormal) >= 0.0f ? 1.0f : -1.0f;
        return Ray{f.position + (side * geometry->epsilon()) * f.geometricNormal, direction};
    }

    static SurfaceFrame facetFrame(SurfaceFrame f) {
        f.normal = f.geometricNormal;
        glm::vec3 t = f.tangent - f.normal * glm::dot(f.normal, f.tangent);
        float len2 = glm::dot(t, t);
        f.tangent = len2 > 1e-12f ? t / std::sqrt(len2) : shading::orthonormalTangent(f.normal);
        return f;
    }

    // `ray` has already been found to hit at `hit`; returns the radiance it carries back.
    // flatten: GCC inlines the whole shared BSDF (sample, eval, pdf) into the loop, where it
    // otherwise calls them out of line with the ~100-byte BsdfParams copied per call; with them
    // inline it also shares the common terms of eval and pdf. Same bits; 6% fewer instructions
    // per path on the canonical sphere scene (callgrind).
    [[gnu::flatten]] glm::vec3 radiance(Ray ray, RayHit hit, PathSampler& sampler) const {
        constexpr float kInfinity = std::numeric_limits<float>::infinity();
        glm::vec3 L(0.0f);
        glm::vec3 beta(1.0f);
        float etaScale = 1.0f;
        float bsdfPdf = 0.0f;  // density of the BSDF sample that produced `ray`
        for (int depth = 0;; ++depth) {
            if (depth == maxDepth) break;
            // The light sample's direction first: it does not depend on the surface, and its
            // table reads (the CDFs, the texel's cells) then overlap the frame's arithmetic
            // instead of stalling the path (`trace` of the canonical sphere at 2048 spp, five
            // alternated runs: 3.73-3.99 s against 3.99-5.03 s). One 2D point: the map's CDF
            // inversion takes the texel, the cell and the position in it from its two
            // coordinates (environment_map.h).
            EnvironmentSample ls;
            if (strategy != Strategy::BsdfOnly)
                ls = environment.map->sampleDirection(sampler.next2D());
            SurfaceFrame surface = geometry->frame(ray, hit);
            // Where the interpolated shading normal and the facet disagree about the side the
            // ray arrives from (silhouettes of coarse meshes), the facet's normal shades: else a
            // ray from outside would count as inside the glass, or an opaque surface would
            // scatter into the object (shading normals conserve neither energy nor sides,
            // Veach 1997 sec. 5.3). The analytic sphere never takes this branch.
            if ((glm::dot(ray.direction, surface.geometricNormal) < 0.0f) !=
                (glm::dot(ray.direction, surface.normal) < 0.0f))
                surface = facetFrame(surface);
            LocalFrame frame{surface.tangent, glm::cross(surface.normal, surface.tangent),
                             surface.normal};
            glm::vec3 wo = frame.toLocal(-ray.direction);
            if (opaque() && wo.z < 0.0f) {
                frame.n = -frame.n;
                frame.b = -frame.b;
                wo.y = -wo.y;
                wo.z = -wo.z;
            }
            // The wo-only terms (lobe probabilities, the Kulla-Conty loss) once per vertex.
            const shading::BsdfVertex vertex = shading::makeBsdfVertex(bsdf, wo);

            // Next-event estimation: one environment sample, shadow-tested.
            if (strategy != Strategy::BsdfOnly && ls.pdf > 0.0f) {
                glm::vec3 wiWorld = environment.toWorld(ls.direction);
                glm::vec3 wi = frame.toLocal(wiWorld);
                // An opaque BSDF is 0 at or below the grazing cosine (evalBsdfVertex), where
                // about half of a convex surface's light samples land: skip its value.
                if (!opaque() || wi.z > shading::BSDF_COS_EPSILON) {
                    // The value and the MIS density together: they share the half vector and
                    // GGX's D (the density is wasted only on shadowed samples, where the
                    // occlusion ray costs far more).
                    const shading::BsdfValue value = shading::evalPdfBsdfVertex(bsdf, vertex, wi);
                    const glm::vec3 f = value.f;
                    if (f.x > 0.0f || f.y > 0.0f || f.z > 0.0f) {
                        if (!geometry->occluded(spawn(surface, wiWorld), kInfinity)) {
                            float weight = 1.0f;
                            if (strategy == Strategy::Mis)
                                weight = powerHeuristic(environment.misDensity(ls), value.pdf);
                            // The radiance only now: most samples ended above (below the
                            // horizon or shadowed), and lookupUv is the same either way.
                            L += beta * f * (std::abs(wi.z) * weight / ls.pdf) *
                                 environment.map->lookupUv(ls.uv);
                        }
                    }
                }
            }

            // Continue the path by BSDF sampling. Opaque materials draw the strategy and the
            // direction from one 2D point (the choice's number rescaled, bsdf.glsl): one sampler
            // request less per bounce; a dielectric's own choice needs a third number.
            glm::vec3 u;
            if (opaque()) {
                u = shading::bsdfSampleUniformsFrom2D(vertex.lobes, sampler.next2D());
            } else {
                float uLobe = sampler.next1D();
                glm::vec2 uDirection = sampler.next2D();
                u = glm::vec3(uLobe, uDirection.x, uDirection.y);
            }
            shading::BsdfSample bs = shading::sampleBsdfVertex(bsdf, vertex, u);
            if (!(bs.pdf > 0.0f)) break;
            glm::vec3 throughput = bs.f * (std::abs(bs.wi.z) / bs.pdf);
            if (!(throughput.x > 0.0f || throughput.y > 0.0f || throughput.z > 0.0f)) break;
            beta *= throughput;
            // A refraction changes radiance by 1 / eta'^2; roulette on the eta-free throughput
            // (pbrt-v4's etaScale) so that paths inside glass are not killed for it.
            if (wo.z * bs.wi.z < 0.0f)
                etaScale *= wo.z > 0.0f ? bsdf.eta * bsdf.eta : 1.0f / (bsdf.eta * bsdf.eta);
            bsdfPdf = bs.pdf;
            glm::vec3 wiWorld = frame.toWorld(bs.wi);
            ray = spawn(surface, glm::normalize(wiWorld));

            if (!geometry->intersect(ray, kInfinity, hit)) {
                if (strategy == Strategy::Mis) {
                    EnvironmentLookup le = environment.radianceAndMisDensity(ray.direction);
                    L += beta * le.radiance * powerHeuristic(bsdfPdf, le.pdf);
                } else if (strategy == Strategy::BsdfOnly) {
                    L += beta * environment.radiance(ray.direction);
                }
                break;
            }

            // Russian roulette (pbrt-v4 PathIntegrator): survive with the throughput's size.
            if (depth + 1 >= kRussianRouletteDepth) {
                float rrBeta = shading::maxComponent(beta) * etaScale;
                if (rrBeta < 1.0f) {
                    float q = glm::max(0.0f, 1.0f - rrBeta);
                    if (sampler.nextIndependent() < q) break;
                    beta /= 1.0f - q;
                }
            }
        }
        return L;
    }
};

}  // namespace pbr::trace
