// lobe_fades.glsl — the perceptual-roughness ranges over which ibl_shading.glsl fades in its reads
// for rough lobes (the measurements that chose them are next to their use there). The renderer
// reads the same file (src/raster/renderer.cpp) to compile a read out for a material below its
// range, where its weight is exactly 0: llvmpipe runs both sides of a branch, and the grazing
// read cost red_plastic's frame a prefiltered lookup per pixel it then discarded. The same holds
// for the sharp lobes' equirect taps (kSharpAlpha) on a material whose lobes are wider than
// kSharpAlpha.y at every view but the rim's (kSharpGrazingNoV).
#ifndef PBR_RASTER_LOBE_FADES_GLSL
#define PBR_RASTER_LOBE_FADES_GLSL

// Schlick's grazing part B read toward the far horizon (grazingLobeRadiance).
const vec2 kGrazingFade = vec2(0.4f, 0.5f);
// The F0 A part of the roughest lobes from the diffuse moments (roughLobeRadiance).
const vec2 kRoughLobeFade = vec2(0.8f, 0.9f);

// The GGX alpha range over which the lobes' taps move from the source equirect to the
// prefiltered chain (reflectedLobeRadiance, footprintLobeRadiance).
const vec2 kSharpAlpha = vec2(0.002f, 0.008f);
// The geometric-mean perceptual roughness sqrt(sqrt(alphaX alphaY)) over which the reflected
// lobe's narrowing across the plane of incidence (NoV) fades out (reflectedLobeRadiance).
const vec2 kNarrowingFade = vec2(0.3f, 0.9f);
// The views nearer grazing than this NoV may lose the sharp lobes' equirect taps: a rough
// material (GGX alpha >= ~0.1) needs them only on the rim of a curved model, NoV alpha <
// kSharpAlpha.y (renderer.cpp; the measured cost of this bound in the reference table there).
const float kSharpGrazingNoV = 0.15f;

#endif  // PBR_RASTER_LOBE_FADES_GLSL
