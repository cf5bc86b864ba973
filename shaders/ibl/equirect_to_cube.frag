// equirect_to_cube.frag — resamples the equirectangular environment into one cube face, through
// the one shared direction<->uv mapping (shared/equirect.glsl).
#include "../shared/bridge.glsl"
#include "../shared/equirect.glsl"
#include "cube_face.glsl"

uniform sampler2D uEquirect;
uniform int uFace;
uniform float uSize;
// Equirect mip whose texel matches a cube texel, so a large map does not alias.
uniform float uSourceLod;

out vec4 fragColor;

void main() {
    vec3 direction = cubeFaceDirection(uFace, gl_FragCoord.xy / uSize);
    vec2 uv = equirectUvFromDirection(direction);
    fragColor = vec4(textureLod(uEquirect, uv, uSourceLod).rgb, 1.0f);
}
