// refined_specular.glsl — the GGX specular and the clearcoat lobes against the environment by
// filtered importance sampling, spread over the passes of a refinement (Renderer::render's
// refinePasses, the GUI when the view stands still). Included by ibl_shading.glsl under
// PBR_REFINE only.
//
// Why: the split sum reads a V = N prefiltered lobe at a few taps. Under a map of small bright
// lights (the studio) the highlight's shape is then wrong: too bright at its peak, too dark
// around it, its skirt toward the rim missing. The exact lobe, sampled, is the tracer's
// specular integral (shared BSDF, shared equirect mapping), so the refined image converges to
// the reference instead of to the split sum's approximation (tests/reference: the refined table).
//
// The estimator: visible normals m ~ D_wo(m) (Heitz 2018, the shared sampleGgxVndf), wi =
// reflect(-wo, m), weight F(wo.m) G2(wo, wi) / G1(wo) (the shared BSDF's f cos / pdf), each
// sample reading the equirect's mip whose texel covers the sample's share of the lobe,
// 1 / (N pdf) sr (Colbert & Krivanek 2007, "GPU-Based Importance Sampling", GPU Gems 3 ch. 20,
// eq. 13), which trades the noise of N point reads for a blur of about one sample's spacing.
// The N = P S points (1024) of the P passes of S samples are one Hammersley set (the shared
// hammersley), turned in each pixel by its own rotation (Cranley-Patterson), so that
// neighbouring pixels' errors are independent noise, which averages out over a pixel's
// supersamples and across the image, rather than the same aliasing of the lights everywhere.
// Pass k takes points k, k + P, k + 2P, ...: the passes so far then spread over the whole
// square (x = i / N in S strata, y the radical inverse), so the running mean the GUI shows is
// already a fair estimate, where a prefix k S ... (k + 1) S - 1 would be a slice of x. The
// passes' mean is the same N-point estimate however N is split into passes (to float rounding).
// relMAE against the tracer (studio, 128x128 at 2x2 supersamples, 1024 samples, lod bias 0.5):
// the same points in every pixel, copper 0.0268, rough_aluminium 0.0329, brushed_steel 0.0357;
// rotated 0.0257, 0.0295, 0.0300 (the same points in every pixel as a (0, 2)-sequence, van der
// Corput x Sobol's second dimension, instead of Hammersley: copper 0.0385 without
// supersampling, against 0.0297).
#ifndef PBR_RASTER_REFINED_SPECULAR_GLSL
#define PBR_RASTER_REFINED_SPECULAR_GLSL

// Added to the footprint's mip level, log2 of the sample's share (Colbert & Krivanek add 1 to
// hide the aliasing of 16-40 samples). relMAE against the tracer (studio, 128x128 at 2x2
// supersamples, rotated points), copper / rough_aluminium / brushed_steel / polished_gold /
// rubber: bias 1 0.0348/0.0457/0.0408/0.0234/0.0123, 0.5 0.0257/0.0295/0.0300/-/-, 0
// 0.0217/0.0268/0.0287/0.0145/0.0127, -0.5 0.0237/0.0360/0.0337/0.0141/0.0162 (too sharp a
// read of too few samples: noise).
const float kRefineLodBias = 0.0f;

uniform uint uRefinePass;     // k, 0-based
uniform uint uRefinePasses;   // P
uniform uint uRefineSamples;  // S, per pass (raster::RefinePass: P S = raster::kRefineSamples)

// This fragment's share of the refinement, set up once for every sampled lobe: the view in the
// shading frame, the pass's points and the equirect's texel size.
struct RefineSampling {
    vec3 wo;            // V in (T, B, N)
    vec2 rotation;      // this pixel's Cranley-Patterson rotation of the point set
    uint passes, samplesPerPass;
    uint totalSamples;  // N = P S
    float uvTexelArea;   // 1 / (W H): an equirect texel's area in uv
};

RefineSampling refineSampling(vec3 N, vec3 T, vec3 B, vec3 V) {
    RefineSampling s;
    s.wo = vec3(dot(V, T), dot(V, B), max(dot(V, N), 1e-4f));
    // A hash of the pixel, so that neighbouring pixels' errors are independent noise rather
    // than the same aliasing: the "lowbias32" integer hash (C. Wellons, "Prospecting for hash
    // functions", 2018), twice.
    uvec2 q = uvec2(gl_FragCoord.xy);
    uint h = q.x * 1973u + q.y * 9277u;
    h = (h ^ (h >> 16)) * 0x7feb352du;
    h = (h ^ (h >> 15)) * 0x846ca68bu;
    h ^= h >> 16;
    uint g = h * 0x9e3779b9u + 0x7f4a7c15u;
    g = (g ^ (g >> 16)) * 0x7feb352du;
    g = (g ^ (g >> 15)) * 0x846ca68bu;
    g ^= g >> 16;
    s.rotation = vec2(float(h >> 8), float(g >> 8)) * (1.0f / 16777216.0f);
    s.passes = max(uRefinePasses, 1u);
    s.samplesPerPass = max(uRefineSamples, 1u);
    s.totalSamples = s.passes * s.samplesPerPass;
    vec2 texels = vec2(textureSize(uEquirect, 0));
    s.uvTexelArea = 1.0f / (texels.x * texels.y);
    return s;
}

// Point i of this pass.
vec2 refinePoint(RefineSampling s, uint i) {
    return fract(hammersley(i * s.passes + uRefinePass, s.totalSamples) + s.rotation);
}

// The equirect's radiance toward world direction d for a sample of density pdf (per sr) among
// all the refinement's samples.
vec3 refineRadiance(RefineSampling s, vec3 d, float pdf) {
    vec3 e = envDirection(d);
    float texel = s.uvTexelArea * equirectSolidAngleDensityFromSin(safeSqrt(1.0f - e.y * e.y));
    float share = 1.0f / (float(s.totalSamples) * max(pdf, 1e-8f));
    float lod = max(0.5f * log2(share / max(texel, 1e-12f)) + kRefineLodBias, 0.0f);
    return textureLod(uEquirect, equirectUvFromDirection(e), lod).rgb;
}

// The GGX specular reflection's radiance toward V over this pass's samples: the shared specular
// lobe (evalSpecularGGXWithD) over its visible-normal density (pdfSpecularVndfWithD), as
// p.specularWeight then scales. coatScale: the clearcoat above it, whose transmittance each
// pair keeps (clearcoatTransmittance, shared/bsdf.glsl's layering).
vec3 refinedSpecular(RefineSampling s, BsdfParams p, vec3 N, vec3 T, vec3 B, float coatScale) {
    vec3 sum = vec3(0.0f);
    for (uint i = 0u; i < s.samplesPerPass; ++i) {
        vec3 m = sampleGgxVndf(s.wo, refinePoint(s, i), p.alphaX, p.alphaY);
        vec3 wi = reflect(-s.wo, m);
        if (wi.z <= 0.0f) continue;
        float D = D_GGX_Aniso(m, p.alphaX, p.alphaY);
        float pdf = pdfSpecularVndfWithD(s.wo, m, D, p.alphaX, p.alphaY);
        if (!(pdf > 0.0f)) continue;
        vec3 L = refineRadiance(s, wi.x * T + wi.y * B + wi.z * N, pdf);
        vec3 f = evalSpecularGGXWithD(s.wo, wi, D, p.specularF0, p.alphaX, p.alphaY);
        sum += L * f * (clearcoatTransmittance(coatScale, dot(s.wo, m)) * wi.z / pdf);
    }
    return sum * (1.0f / float(s.samplesPerPass));
}

// The clearcoat's radiance toward V per unit clearcoat: GTR1 normals (the shared sampleGtr1),
// weight f cos / pdf of the shared evalClearcoat and pdfClearcoat. Its tails are far heavier
// than GGX's, which the split sum's few GGX reads of coatLobeRadiance cannot hold.
vec3 refinedClearcoat(RefineSampling s, vec3 N, vec3 T, vec3 B, float alpha) {
    vec3 sum = vec3(0.0f);
    for (uint i = 0u; i < s.samplesPerPass; ++i) {
        vec3 m = sampleGtr1(refinePoint(s, i), alpha);
        vec3 wi = reflect(-s.wo, m);
        if (wi.z <= 0.0f) continue;
        float pdf = pdfClearcoat(s.wo, wi, alpha);
        if (!(pdf > 0.0f)) continue;
        vec3 L = refineRadiance(s, wi.x * T + wi.y * B + wi.z * N, pdf);
        sum += L * (evalClearcoat(s.wo, wi, m, alpha) * wi.z / pdf);
    }
    return sum * (1.0f / float(s.samplesPerPass));
}

#endif  // PBR_RASTER_REFINED_SPECULAR_GLSL
