// display.frag — the previewer's view onto the window: linear radiance from the raster target
// and/or the traced film, exposed, tone mapped and sRGB-encoded by the shared tonemap.glsl
// (the same displayEncode the PNG writer uses), or a heat map shown as it is.
#include "../shared/bridge.glsl"
#include "../shared/tonemap.glsl"

uniform sampler2D uRaster;  // linear radiance, GL orientation (row 0 at the bottom)
uniform sampler2D uTraced;  // linear radiance, image orientation (row 0 at the top)
uniform sampler2D uHeat;    // linear heat-map colours (diff::flipHeatmap), image orientation
uniform int uMode;          // 0 raster, 1 traced, 2 split, 3 heat map, 4 raster as it is
uniform float uSplitX;      // split: window x of the divider, in pixels
uniform vec2 uOrigin;       // window pixel of the view's lower-left corner
uniform vec2 uSize;         // the view's size in pixels
uniform float uExposureEv;
uniform int uTonemap;

out vec4 fragColor;

void main() {
    vec2 uv = (gl_FragCoord.xy - uOrigin) / uSize;
    vec2 imageUv = vec2(uv.x, 1.0f - uv.y);
    if (uMode == 4) {
        // The refinement's running mean (DisplayPass::accumulateRefinePass): linear, with coverage.
        fragColor = texture(uRaster, uv);
        return;
    }
    if (uMode == 3) {
        fragColor = vec4(srgbEncode(texture(uHeat, imageUv).rgb), 1.0f);
        return;
    }
    bool traced = uMode == 1 || (uMode == 2 && gl_FragCoord.x >= uSplitX);
    vec3 linear = traced ? texture(uTraced, imageUv).rgb : texture(uRaster, uv).rgb;
    fragColor = vec4(displayEncode(linear, uExposureEv, uTonemap), 1.0f);
}
