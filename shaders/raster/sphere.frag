// sphere.frag — the built-in unit sphere as a ray-cast impostor: each fragment of a hull around
// the silhouette (raster/sphere.vert) intersects the camera rays of its pixel with the exact
// sphere the path tracer traces (the shared sphere.glsl: hit, normal, tangent, bitangent), so
// both renderers see the same silhouette and frame; the shading is the meshes' (shadeSurface).
// The coverage of each sample of the MSAA pattern is its own ray's hit, and the pixel is written
// once, as the box resolve of those samples would give it: the shading (once per pixel, as MSAA
// shades) times the covered fraction, alpha = that fraction. The hull is convex and drawn
// alone, so each pixel is written at most once and no depth is tested: the renderer composites
// the background behind the coverage.
#include "surface_shading.glsl"
#include "../shared/sphere.glsl"

// The camera ray through GL window position (x, y) (pixel centres at +0.5, row 0 at the bottom)
// is normalize(uRayBase + x uRayDx + y uRayDy): primaryRayDirection (src/core/camera.h) with the
// film's rows counted from the bottom.
uniform vec3 uRayBase;
uniform vec3 uRayDx;
uniform vec3 uRayDy;
// The multisampled target's samples (glGetMultisamplefv positions in [0, 1)^2 of the pixel; one
// sample at the centre without MSAA). At most 32 (SamplePattern in src/raster/renderer.h).
const int kMaxSamples = 32;
uniform int uSampleCount;
uniform vec2 uSamplePositions[kMaxSamples];
// The discriminant below which no sample of a 2x2 quad can hit (sphere_impostor.cpp: the
// distance of the quad centre's ray from the sphere's centre exceeds 1 by more than any ray of
// the quad can differ from it).
uniform float uQuadMissDiscriminant;

vec3 cameraRay(vec2 window) { return normalize(uRayBase + window.x * uRayDx + window.y * uRayDy); }

void main() {
    // The cheap test first, the same for the four fragments of a 2x2 quad (so the derivatives
    // in shadeIbl stay defined): a quad whose rays all miss is discarded before any shading, and
    // llvmpipe skips a block once every lane is discarded.
    vec2 quadCentre = floor(0.5f * gl_FragCoord.xy) * 2.0f + 1.0f;
    if (sphereDiscriminant(uEye, cameraRay(quadCentre)) < uQuadMissDiscriminant) discard;

    // Coverage: each sample's ray hits, or not, as the tracer's primary ray through it would
    // (sphereHit: sphereIntersect's test without its root and division, 2.5% of the frame's CPU
    // time at 720p).
    vec2 pixel = floor(gl_FragCoord.xy);
    int covered = 0;
    vec2 coveredSum = vec2(0.0f);
    for (int i = 0; i < uSampleCount; ++i) {
        vec2 position = pixel + uSamplePositions[i];
        if (sphereHit(uEye, cameraRay(position))) {
            covered += 1;
            coveredSum += position;
        }
    }
    // A fully covered pixel shades at its centre, as the mesh path; an edge pixel at the mean of
    // its covered samples, a point of the (convex) silhouette, where the covered part of the
    // pixel is. Fragments of the quad with no covered sample still run to the end, writing
    // nothing, so that their neighbours' derivatives see a continued surface: their ray's
    // closest approach, pushed onto the sphere by sphereFrame.
    vec2 shadingPosition = covered > 0 && covered < uSampleCount
                               ? coveredSum / float(covered)
                               : gl_FragCoord.xy;
    vec3 direction = cameraRay(shadingPosition);
    float t = sphereIntersect(uEye, direction);
    if (!(t > 0.0f)) t = max(-dot(uEye, direction), 0.0f);
    SphereFrame f = sphereFrame(uEye, direction, t);

    vec3 V = -direction;
    vec3 N = f.normal;
    vec3 B = f.bitangent;
    // From inside the sphere (an orbit distance below 1) the eye sees the inner side, shaded as
    // the side facing it, as the meshes' two-sided back faces and the tracer's opaque frames.
    if (dot(N, V) < 0.0f) {
        N = -N;
        B = -B;
    }
    // Radiance premultiplied by coverage, alpha = coverage (shadeSurface's alpha is 1).
    fragColor = shadeSurface(N, f.tangent, B, V) * (float(covered) / float(uSampleCount));
    // After the shading, whose derivatives its neighbours needed.
    if (covered == 0) discard;
}
