// sphere.glsl — the canonical unit sphere at the origin (radius 1), as both renderers see it:
// the ray's hit and the shading frame there. The path tracer traces it (src/trace/geometry.h)
// and the rasterizer ray-casts it per fragment
// (shaders/raster/sphere.frag), so both see the same silhouette, normals and tangents.
#ifndef PBR_SHARED_SPHERE_GLSL
#define PBR_SHARED_SPHERE_GLSL

// Ray-sphere for |P| = 1 with a unit direction: t^2 + 2 b t + c = 0, b = o.d, c = o.o - 1. The
// discriminant is formed as 1 - |o - b d|^2 (Haines et al., Ray Tracing Gems ch. 7, eq. 10),
// which keeps its precision when the ray starts far away (c large) or nearly grazes. It is >= 0
// exactly where the ray's line meets the sphere: the cheap coverage test.
FN float sphereDiscriminant(vec3 origin, vec3 direction) {
    float b = dot(origin, direction);
    vec3 closest = origin - b * direction;
    return 1.0f - dot(closest, closest);
}

// The distance along the unit `direction` to the first hit in front of the origin; a miss is
// any value that is not > 0 (-1, or NaN for a degenerate ray).
FN float sphereIntersect(vec3 origin, vec3 direction) {
    float b = dot(origin, direction);
    float c = dot(origin, origin) - 1.0f;
    // Starting outside (c > 0) and moving away (b >= 0): the roots have product c > 0 and sum
    // -2 b <= 0, so both are <= 0 and would fail the t > 0 test anyway; returning here skips the
    // sqrt and the division. Every ray leaving the convex sphere's outside (shadow rays,
    // reflected paths) takes this exit.
    if (c > 0.0f && b >= 0.0f) return -1.0f;
    vec3 closest = origin - b * direction;
    float discriminant = 1.0f - dot(closest, closest);
    if (discriminant < 0.0f) return -1.0f;
    // q = -(b + sign(b) sqrt(disc)): the root pair is c / q and q, without cancellation.
    float root = sqrt(discriminant);
    float q = -(b + (b >= 0.0f ? root : -root));
    float t0 = c / q;
    float t1 = q;
    if (t0 > t1) {
        t1 = t0;
        t0 = q;
    }
    return t0 > 0.0f ? t0 : t1;
}

// Whether sphereIntersect(origin, direction) finds a hit (is > 0), without its root and
// division: the line meets the sphere (discriminant >= 0) and the hit lies ahead, which from
// outside (c > 0) means moving toward the centre (b < 0) and from inside always holds.
FN bool sphereHit(vec3 origin, vec3 direction) {
    float b = dot(origin, direction);
    float c = dot(origin, origin) - 1.0f;
    vec3 closest = origin - b * direction;
    return 1.0f - dot(closest, closest) >= 0.0f && (b < 0.0f || c <= 0.0f);
}

// The shading frame at the hit origin + t direction: the point projected onto |P| = 1 (so that
// spawned rays start at 1 + offset exactly), the outward normal, the tangent along increasing
// azimuth of equirect.glsl, phi = atan2(x, -z), i.e. dP/dphi ~ (-P.z, 0, P.x) (the glTF UV
// sphere's u runs along it, so its tangents agree), and bitangent = cross(normal, tangent), the
// BSDF frame's +y (path_integrator.h's LocalFrame).
struct SphereFrame {
    vec3 position;
    vec3 normal;
    vec3 tangent;
    vec3 bitangent;
};

FN SphereFrame sphereFrame(vec3 origin, vec3 direction, float t) {
    SphereFrame f;
    f.normal = normalize(origin + t * direction);
    f.position = f.normal;
    vec3 tangent = vec3(-f.normal.z, 0.0f, f.normal.x);
    float len2 = dot(tangent, tangent);
    // At the poles dP/dphi vanishes; any tangent is as good as another there.
    f.tangent = len2 > 1e-12f ? tangent / sqrt(len2) : vec3(1.0f, 0.0f, 0.0f);
    f.bitangent = cross(f.normal, f.tangent);
    return f;
}

#endif  // PBR_SHARED_SPHERE_GLSL
