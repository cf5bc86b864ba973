// background.frag — what the camera sees behind the model: the environment itself (the shared
// equirect mapping on the full-resolution map), a blurred version (a rough prefiltered level),
// a solid colour, or nothing (a clear). Alpha 0 everywhere: the image's alpha is the model's coverage.
#include "../shared/bridge.glsl"
#include "../shared/equirect.glsl"

uniform sampler2D uEquirect;
uniform samplerCube uPrefiltered;
uniform float uBlurLod;
uniform vec3 uColor;
// The camera rays in the map's frame: raster::windowRays turned by rotateY(-rotation) on the CPU
// (rotateY is linear), so the fragment's direction is the tracer's escaping primary ray looked
// up in the map, without a per-fragment rotation or inverse projection.
#include "window_ray.glsl"

layout(location = 0) out vec4 fragColor;

// BACKGROUND_MODE: 0 env, 1 blur, 2 colour (BackgroundKind order; the renderer clears for
// transparent). A compile-time constant, one program per mode: llvmpipe runs every side of a
// branch on a uniform, and the unused lookups were a third of this pass.
#ifndef BACKGROUND_MODE
#define BACKGROUND_MODE 0
#endif

void main() {
#if BACKGROUND_MODE == 2
    fragColor = vec4(uColor, 0.0f);
#else
    // Not normalized: equirectUvFromDirection and the cube lookup take any length (-5% of the
    // pass).
    vec3 d = uRayBase + gl_FragCoord.x * uRayDx + gl_FragCoord.y * uRayDy;
#if BACKGROUND_MODE == 0
    vec3 color = textureLod(uEquirect, equirectUvFromDirection(d), 0.0f).rgb;
#else
    vec3 color = textureLod(uPrefiltered, d, uBlurLod).rgb;
#endif
    fragColor = vec4(color, 0.0f);
#endif
}
