// background.frag — what the camera sees behind the model: the environment itself (the shared
// equirect mapping on the full-resolution map), a blurred version (a rough prefiltered level),
// a solid colour, or nothing (a clear). Alpha 0 everywhere: the image's alpha is the model's coverage.
#include "../shared/bridge.glsl"
#include "../shared/equirect.glsl"

uniform sampler2D uEquirect;
uniform samplerCube uPrefiltered;
uniform float uBlurLod;
uniform float uEnvRotation;
uniform vec3 uColor;
uniform mat4 uInverseViewProjection;
uniform vec2 uViewport;
uniform vec3 uEye;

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
    vec2 ndc = 2.0f * gl_FragCoord.xy / uViewport - 1.0f;
    vec4 farPoint = uInverseViewProjection * vec4(ndc, 1.0f, 1.0f);
    vec3 d = rotateY(normalize(farPoint.xyz / farPoint.w - uEye), -uEnvRotation);
#if BACKGROUND_MODE == 0
    vec3 color = textureLod(uEquirect, equirectUvFromDirection(d), 0.0f).rgb;
#else
    vec3 color = textureLod(uPrefiltered, d, uBlurLod).rgb;
#endif
    fragColor = vec4(color, 0.0f);
#endif
}
