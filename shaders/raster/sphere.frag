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
#include "window_ray.glsl"

// The multisampled target's samples (glGetMultisamplefv positions in [0, 1)^2 of the pixel; one
// sample at the centre without MSAA). At most 32 (SamplePattern in src/raster/renderer.h).
const int kMaxSamples = 32;
uniform int uSampleCount;
uniform vec2 uSamplePositions[kMaxSamples];
// The discriminant below which no sample of a 2x2 quad can hit (sphere_impostor.cpp: the
// distance of the quad centre's ray from the sphere's centre exceeds 1 by more than any ray of
// the quad can differ from it), and above which every sample hits (falls short of 1 by more).
uniform float uQuadMissDiscriminant;
uniform float uQuadHitDiscriminant;

void main() {
    // The cheap test first, the same for the four fragments of a 2x2 quad (so the derivatives
    // in shadeIbl stay defined): a quad whose rays all miss is discarded before any shading, and
    // llvmpipe skips a block once every lane is discarded.
    vec2 quadCentre = floor(0.5f * gl_FragCoord.xy) * 2.0f + 1.0f;
    vec3 quadRay = cameraRay(quadCentre);
    float quadDiscriminant = sphereDiscriminant(uEye, quadRay);
    if (quadDiscriminant < uQuadMissDiscriminant) discard;

    // Coverage: each sample's ray hits, or not, as the tracer's primary ray through it would
    // (sphereHit: sphereIntersect's test without its root and division). A quad well inside the
    // silhouette is covered whole without the test: its lanes run the loop 0 times, and llvmpipe
    // leaves a loop once all lanes have (the loop was ~13% of the frame's CPU time outside the
    // shading at 720p).
    bool quadCovered = quadDiscriminant > uQuadHitDiscriminant && dot(uEye, quadRay) < 0.0f;
    int tested = quadCovered ? 0 : uSampleCount;
    vec2 pixel = floor(gl_FragCoord.xy);
    int covered = quadCovered ? uSampleCount : 0;
    vec2 coveredSum = vec2(0.0f);
    for (int i = 0; i < tested; ++i) {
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
