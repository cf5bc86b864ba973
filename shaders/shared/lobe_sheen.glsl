// lobe_sheen.glsl — Burley's cloth sheen: a Schlick-shaped grazing lobe.
#ifndef PBR_SHARED_LOBE_SHEEN_GLSL
#define PBR_SHARED_LOBE_SHEEN_GLSL

#include "fresnel.glsl"

// Burley 2012 sec. 5.5: f = sheen * C_sheen * (1 - LoH)^5, no 1/pi (as in disney.brdf).
// Sampled with sampleCosineHemisphere; its albedo is below 0.25 for sheen = 1.
FN vec3 evalSheen(vec3 sheenColor, float LoH) { return sheenColor * F_SchlickWeight(LoH); }

#endif  // PBR_SHARED_LOBE_SHEEN_GLSL
