// background.frag — what the camera sees behind the model: the environment itself (the shared
// equirect mapping on the full-resolution map), a blurred version (a rough prefiltered level),
// a solid colour, or nothing. Alpha 0 everywhere: the image's alpha is the model's coverage.
#include "../shared/bridge.glsl"
#include "../shared/equirect.glsl"

uniform sampler2D uEquirect;
uniform samplerCube uPrefiltered;
uniform float uBlurLod;
uniform float uEnvRotation;
uniform int uMode;  // 0 env, 1 blur, 2 colour, 3 transparent (BackgroundKind order)
uniform vec3 uColor;
uniform mat4 uInverseViewProjection;
uniform vec2 uViewport;
uniform vec3 uEye;

layout(location = 0) out vec4 fragColor;

void main() {
    vec2 ndc = 2.0f * gl_FragCoord.xy / uViewport - 1.0f;
    vec4 farPoint = uInverseViewProjection * vec4(ndc, 1.0f, 1.0f);
    vec3 d = rotateY(normalize(farPoint.xyz / farPoint.w - uEye), -uEnvRotation);
    vec3 color = vec3(0.0f);
    if (uMode == 0)
        color = textureLod(uEquirect, equirectUvFromDirection(d), 0.0f).rgb;
    else if (uMode == 1)
        color = textureLod(uPrefiltered, d, uBlurLod).rgb;
    else if (uMode == 2)
        color = uColor;
    fragColor = vec4(color, 0.0f);
}
