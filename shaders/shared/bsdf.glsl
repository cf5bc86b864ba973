// bsdf.glsl — the Disney principled BSDF: every lobe combined, with eval, pdf and sampling.
//
// Structure (Burley 2012; transmission after Burley 2015), in the local frame (+z normal):
//   f = clearcoat f_coat + (1 - clearcoat F_coat(LoH)) f_base            (both sides above)
//   f_base = w_d [baseColor mix(Fd_Burley, Fd_SubsurfaceHK, subsurface) + f_sheen]
//          + w_s [f_GGX(Cspec0) + F_ms f_ms]  + w_t f_dielectric,reflect
//   f = w_t sqrt(baseColor) f_dielectric,transmit                         (opposite sides)
//   f = w_t f_dielectric,reflect                                          (both below: inside)
// with w_d = (1 - metallic)(1 - transmission), w_t = (1 - metallic) transmission, w_s = 1 - w_t,
// Cspec0 = mix(0.08 specular mix(1, tint, specularTint), baseColor, metallic).
//
// Deviations from Burley 2012, and why:
// - Smith G is height-correlated (Heitz 2014) instead of separable: it is the exact G for GGX.
// - The clearcoat's masking is GTR1's exact Smith G (microfacet.glsl), not GGX's at alpha 0.25.
// - The clearcoat layer attenuates the base by (1 - clearcoat F_coat(LoH)) as the issue's
//   layering asks, and the coat has no extra 0.25 factor: with F0 = 0.04 its strength is already
//   that of a physical ior-1.5 coat.
// - Energy compensation (Kulla-Conty 2017, energy.glsl) can be added to the GGX base lobe.
// - Transmission (Burley 2015) uses the exact dielectric Fresnel (TIR) and is tinted by
//   sqrt(baseColor) per interface crossing, so a ray through an object is tinted by baseColor.
// - Roughness 0 is GGX with alpha = GGX_ALPHA_MIN, not a delta lobe.
#ifndef PBR_SHARED_BSDF_GLSL
#define PBR_SHARED_BSDF_GLSL

#include "energy.glsl"
#include "fresnel.glsl"
#include "lobe_dielectric.glsl"
#include "lobe_diffuse.glsl"
#include "lobe_sheen.glsl"
#include "lobe_specular.glsl"
#include "material.glsl"
#include "warp.glsl"

// Cosines below this are grazing: the 1 / (NoL NoV) of the microfacet terms would leave float
// range, and the lobes vanish there anyway (G -> 0).
const float BSDF_COS_EPSILON = 1e-6f;

// Everything the lobes need, derived once per shading point from a Material
// (in the getXInfo(info) -> info manner of the glTF Sample Viewer).
struct BsdfParams {
    int model;
    vec3 diffuseColor;  // w_d baseColor
    vec3 sheenColor;    // w_d sheen mix(1, tint, sheenTint)
    float perceptualRoughness;
    float subsurface;
    vec3 specularF0;  // Cspec0
    float specularWeight;  // w_s
    float alphaX;
    float alphaY;
    float clearcoat;
    float clearcoatAlpha;
    float transmissionWeight;  // w_t
    vec3 transmissionColor;    // sqrt(baseColor), applied per interface crossing
    float eta;
    bool energyCompensation;
    float msRoughness;  // perceptual roughness of the isotropic GGX used for the E tables
    float msEavgLoss;  // 1 - E_avg of that GGX
    vec3 msFresnel;  // F_ms
    // Material-only parts of the per-vertex terms (makeBsdfVertex, the Kulla-Conty lobe), computed
    // here once rather than at every path vertex; the path tracer reads them, the rasterizer
    // calls neither and only uploads them (its shaders pass the struct whole).
    MsTableRow msRow;  // the energy table's rows about msRoughness
    float diffuseStrategyAlbedo;  // the diffuse strategy's albedo estimate without the F_ms part
    float msStrategyAlbedo;  // specularWeight luminance(F_ms): that part per unit 1 - E(NoV)
    float specularF0Luminance;  // luminance(Cspec0)
};

// Probabilities of choosing each sampling strategy for a given wo; they sum to 1.
struct LobeProbabilities {
    float diffuse;  // cosine hemisphere: Burley/subsurface, sheen and the multiple-scatter lobe
    float specular;  // GGX VNDF
    float clearcoat;  // GTR1
    float transmission;  // dielectric reflect/refract
};

struct BsdfSample {
    vec3 wi;
    vec3 f;  // the whole BSDF at (wo, wi), not just the chosen lobe
    float pdf;  // the combined density, for MIS; 0 means no sample
};

FN BsdfParams makeBsdfParams(Material material, bool energyCompensation) {
    BsdfParams p;
    vec3 baseColor = clamp(material.baseColor, vec3(0.0f), vec3(1.0f));
    float metallic = saturate(material.metallic);
    float transmission = saturate(material.transmission);
    float roughness = saturate(material.roughness);
    float lum = luminance(baseColor);
    // Burley 2012: the tint colour is the base hue at unit luminance.
    vec3 tint = lum > 0.0f ? baseColor / lum : vec3(1.0f);
    float diffuseWeight = (1.0f - metallic) * (1.0f - transmission);

    p.model = material.model;
    p.perceptualRoughness = roughness;
    p.subsurface = saturate(material.subsurface);
    p.diffuseColor = baseColor * diffuseWeight;
    p.sheenColor = saturate(material.sheen) * mix(vec3(1.0f), tint, saturate(material.sheenTint)) *
                   diffuseWeight;
    // 0.08 specular maps the artist's [0,1] to F0 in [0, 0.08]; 0.5 gives 0.04 (Burley 2012).
    vec3 dielectricF0 =
        0.08f * saturate(material.specular) * mix(vec3(1.0f), tint, saturate(material.specularTint));
    p.specularF0 = mix(dielectricF0, baseColor, metallic);
    p.transmissionWeight = (1.0f - metallic) * transmission;
    p.specularWeight = 1.0f - p.transmissionWeight;
    // Burley 2012 eq. (13)'s aspect; 0.9 keeps the aspect ratio at most 10:1.
    float aspect = sqrt(1.0f - 0.9f * saturate(material.anisotropic));
    float alpha = roughness * roughness;
    p.alphaX = max(GGX_ALPHA_MIN, alpha / aspect);
    p.alphaY = max(GGX_ALPHA_MIN, alpha * aspect);
    p.clearcoat = saturate(material.clearcoat);
    p.clearcoatAlpha = mix(0.1f, 0.001f, saturate(material.clearcoatGloss));
    p.transmissionColor = sqrt(baseColor);
    p.eta = max(material.ior, DIELECTRIC_ETA_MIN);
    p.energyCompensation = energyCompensation;
    // Anisotropic GGX is compensated with the isotropic table at the geometric-mean alpha.
    p.msRoughness = sqrt(sqrt(p.alphaX * p.alphaY));
    p.msEavgLoss = ggxEavgLoss(p.msRoughness);
    p.msFresnel =
        energyCompensation ? multipleScatterFresnel(p.specularF0, p.msEavgLoss) : vec3(0.0f);
    if (material.model == MATERIAL_MODEL_LAMBERT) {
        p.diffuseColor = baseColor;
        p.sheenColor = vec3(0.0f);
        p.specularWeight = 0.0f;
        p.clearcoat = 0.0f;
        p.transmissionWeight = 0.0f;
        p.msFresnel = vec3(0.0f);
    }
    p.msRow = msTableRow(p.msRoughness);
    // Estimated albedo of each strategy's lobes (lobeProbabilitiesWithLoss); the sheen albedo is
    // below 0.25 (lobe_sheen).
    p.diffuseStrategyAlbedo = luminance(p.diffuseColor) + 0.25f * luminance(p.sheenColor);
    p.msStrategyAlbedo = energyCompensation ? p.specularWeight * luminance(p.msFresnel) : 0.0f;
    p.specularF0Luminance = luminance(p.specularF0);
    return p;
}

// What the BSDF needs of wo alone, computed once per shading point: a path tracer evaluates
// several wi for one wo (the light sample, the BSDF sample and both MIS densities), and these
// terms do not depend on wi. evalBsdf, pdfBsdf and sampleBsdf are the *Vertex functions below
// applied to makeBsdfVertex(p, wo), so both forms return the same bits.
struct BsdfVertex {
    vec3 wo;
    LobeProbabilities lobes;
    float msLossV;  // ggxEnergyLoss(NoV) of the Kulla-Conty lobe; 0 where that lobe is off
};

// lobeProbabilities with the Kulla-Conty loss at wo already known (0 where compensation is off).
FN LobeProbabilities lobeProbabilitiesWithLoss(BsdfParams p, vec3 wo, float msLossV) {
    LobeProbabilities w;
    w.diffuse = 0.0f;
    w.specular = 0.0f;
    w.clearcoat = 0.0f;
    w.transmission = 0.0f;
    if (wo.z <= 0.0f) {
        // Inside the surface only the dielectric scatters.
        if (p.transmissionWeight > 0.0f) w.transmission = 1.0f;
        return w;
    }
    if (p.model == MATERIAL_MODEL_LAMBERT) {
        w.diffuse = 1.0f;
        return w;
    }
    float NoV = wo.z;
    // Estimated albedo of each strategy's lobes (their material parts from makeBsdfParams).
    float diffuse = p.diffuseStrategyAlbedo;
    if (p.energyCompensation) diffuse += p.msStrategyAlbedo * msLossV;
    // luminance(F_Schlick(Cspec0, NoV)) by the linearity of both (the luminance weights sum to 1):
    // one lerp instead of three. A strategy weight only needs to be positive where its lobe is, so
    // its last bits do not matter to the estimator.
    float specular = p.specularWeight * F_Schlick(p.specularF0Luminance, NoV);
    float clearcoat = p.clearcoat * F_Schlick(CLEARCOAT_F0, NoV);
    float transmission = p.transmissionWeight;
    float total = diffuse + specular + clearcoat + transmission;
    if (total <= 0.0f) {
        // A black material: any valid density will do.
        w.diffuse = 1.0f;
        return w;
    }
    w.diffuse = diffuse / total;
    w.specular = specular / total;
    w.clearcoat = clearcoat / total;
    w.transmission = transmission / total;
    return w;
}

FN BsdfVertex makeBsdfVertex(BsdfParams p, vec3 wo) {
    BsdfVertex v;
    v.wo = wo;
    v.msLossV = 0.0f;
    // The Lambert model has no Kulla-Conty lobe (its msFresnel is 0).
    if (p.energyCompensation && p.model != MATERIAL_MODEL_LAMBERT)
        v.msLossV = ggxEnergyLossRow(wo.z, p.msRow);
    v.lobes = lobeProbabilitiesWithLoss(p, wo, v.msLossV);
    return v;
}

// The reflection part for wo.z, wi.z > BSDF_COS_EPSILON and a Disney (not Lambert) model, with
// the half vector m = normalize(wo + wi) and the GGX lobe's D(m) already known: the value and the
// density at one wi share them (evalPdfBsdfVertex).
FN vec3 evalBsdfReflectionHalfVector(BsdfParams p, BsdfVertex v, vec3 wi, vec3 m, float D) {
    vec3 wo = v.wo;
    float NoV = wo.z;
    float NoL = wi.z;
    float LoH = halfAngleCosine(wo, wi);
    // Terms whose weight is 0 are skipped: mix(a, b, 0) = a and x + 0 = x exactly for the finite
    // values these lobes return, so the result is the same to the bit.
    float diffuseShape = Fd_Burley(NoV, NoL, LoH, p.perceptualRoughness);
    if (p.subsurface > 0.0f)
        diffuseShape =
            mix(diffuseShape, Fd_SubsurfaceHK(NoV, NoL, LoH, p.perceptualRoughness), p.subsurface);
    vec3 base = p.diffuseColor * diffuseShape;
    if (maxComponent(p.sheenColor) > 0.0f) base += evalSheen(p.sheenColor, LoH);
    vec3 specular = evalSpecularGGXWithD(wo, wi, D, p.specularF0, p.alphaX, p.alphaY);
    if (p.energyCompensation)
        specular +=
            p.msFresnel * evalMultipleScatterWithLossRow(v.msLossV, NoL, p.msRow, p.msEavgLoss);
    base += p.specularWeight * specular;
    if (p.transmissionWeight > 0.0f)
        base += vec3(p.transmissionWeight * evalDielectric(wo, wi, p.eta, p.alphaX, p.alphaY));
    if (p.clearcoat <= 0.0f) return base;
    return vec3(p.clearcoat * evalClearcoat(wo, wi, m, p.clearcoatAlpha)) +
           clearcoatTransmittance(p.clearcoat, LoH) * base;
}

FN vec3 evalBsdfReflectionVertex(BsdfParams p, BsdfVertex v, vec3 wi) {
    if (p.model == MATERIAL_MODEL_LAMBERT) return p.diffuseColor * Fd_Lambert();
    vec3 m = normalize(v.wo + wi);
    return evalBsdfReflectionHalfVector(p, v, wi, m, D_GGX_Aniso(m, p.alphaX, p.alphaY));
}

FN vec3 evalBsdfVertex(BsdfParams p, BsdfVertex v, vec3 wi) {
    vec3 wo = v.wo;
    if (wo.z > BSDF_COS_EPSILON && wi.z > BSDF_COS_EPSILON)
        return evalBsdfReflectionVertex(p, v, wi);
    if (p.transmissionWeight <= 0.0f || abs(wo.z) <= BSDF_COS_EPSILON ||
        abs(wi.z) <= BSDF_COS_EPSILON || (wo.z > 0.0f && wi.z > 0.0f))
        return vec3(0.0f);
    float dielectric = p.transmissionWeight * evalDielectric(wo, wi, p.eta, p.alphaX, p.alphaY);
    return wo.z * wi.z < 0.0f ? p.transmissionColor * dielectric : vec3(dielectric);
}

// pdfBsdfVertex for wo.z, wi.z > 0 with m = normalize(wo + wi) and the GGX D(m) known.
FN float pdfBsdfHalfVector(BsdfParams p, BsdfVertex v, vec3 wi, vec3 m, float D) {
    vec3 wo = v.wo;
    LobeProbabilities w = v.lobes;
    float pdf = 0.0f;
    pdf += w.diffuse * pdfCosineHemisphere(wi);
    if (w.specular > 0.0f) pdf += w.specular * pdfSpecularVndfWithD(wo, m, D, p.alphaX, p.alphaY);
    if (w.clearcoat > 0.0f) pdf += w.clearcoat * pdfClearcoat(wo, wi, p.clearcoatAlpha);
    if (w.transmission > 0.0f)
        pdf += w.transmission * pdfDielectric(wo, wi, p.eta, p.alphaX, p.alphaY);
    return pdf;
}

// The combined density of sampleBsdfVertex, usable as the BSDF-side density of MIS.
FN float pdfBsdfVertex(BsdfParams p, BsdfVertex v, vec3 wi) {
    vec3 wo = v.wo;
    LobeProbabilities w = v.lobes;
    if (wo.z > 0.0f && wi.z > 0.0f) {
        vec3 m = normalize(wo + wi);
        return pdfBsdfHalfVector(p, v, wi, m, D_GGX_Aniso(m, p.alphaX, p.alphaY));
    }
    float pdf = 0.0f;
    if (w.transmission > 0.0f)
        pdf += w.transmission * pdfDielectric(wo, wi, p.eta, p.alphaX, p.alphaY);
    return pdf;
}

// The BSDF's value and sampling density at one wi (evalBsdfVertex and pdfBsdfVertex, the same
// bits): where both need the half vector and the GGX D (both sides above, the Disney model) they
// are computed once, which is what a path tracer's light sample and BSDF sample each ask for.
struct BsdfValue {
    vec3 f;
    float pdf;
};

FN BsdfValue evalPdfBsdfVertex(BsdfParams p, BsdfVertex v, vec3 wi) {
    BsdfValue r;
    vec3 wo = v.wo;
    if (wo.z > BSDF_COS_EPSILON && wi.z > BSDF_COS_EPSILON && p.model != MATERIAL_MODEL_LAMBERT) {
        vec3 m = normalize(wo + wi);
        float D = D_GGX_Aniso(m, p.alphaX, p.alphaY);
        r.f = evalBsdfReflectionHalfVector(p, v, wi, m, D);
        r.pdf = pdfBsdfHalfVector(p, v, wi, m, D);
        return r;
    }
    r.f = evalBsdfVertex(p, v, wi);
    r.pdf = pdfBsdfVertex(p, v, wi);
    return r;
}

// The largest float below 1: a rescaled uniform that rounds up to 1 is clamped to it.
const float BSDF_ONE_MINUS_EPSILON = 0.99999994f;

// sampleBsdfVertex's three uniforms from two, for vertices with no transmission strategy (the
// dielectric's reflect/refract choice needs a number of its own): u.x picks the strategy exactly
// as sampleBsdfVertex compares it, and rescaled within the chosen strategy's interval it is again
// uniform on [0, 1) and independent of the choice, so it is the direction's first coordinate
// (pbrt-v4's SampleDiscrete remapping; Pharr, Jakob and Humphreys 2023, sec. A.1).
FN vec3 bsdfSampleUniformsFrom2D(LobeProbabilities w, vec2 u) {
    float start = 0.0f;
    float width = w.diffuse;
    if (u.x >= w.diffuse) {
        start = w.diffuse;
        width = w.specular;
        if (u.x >= w.diffuse + w.specular) {
            start = w.diffuse + w.specular;
            width = w.clearcoat;
        }
    }
    float rescaled = width > 0.0f ? min((u.x - start) / width, BSDF_ONE_MINUS_EPSILON) : 0.0f;
    return vec3(u.x, rescaled, u.y);
}

// Draws wi for the vertex's wo: u.x picks the strategy (and is rescaled for the dielectric's own
// choice), (u.y, u.z) the direction. Returns the whole BSDF value and the combined density.
FN BsdfSample sampleBsdfVertex(BsdfParams p, BsdfVertex v, vec3 u) {
    BsdfSample s;
    s.wi = vec3(0.0f, 0.0f, 1.0f);
    s.f = vec3(0.0f);
    s.pdf = 0.0f;
    vec3 wo = v.wo;
    LobeProbabilities w = v.lobes;
    vec2 uDirection = vec2(u.y, u.z);
    float x = u.x;
    vec3 wi = vec3(0.0f);
    if (x < w.diffuse) {
        wi = sampleCosineHemisphere(uDirection);
    } else if (x < w.diffuse + w.specular) {
        wi = reflect(-wo, sampleGgxVndf(wo, uDirection, p.alphaX, p.alphaY));
    } else if (x < w.diffuse + w.specular + w.clearcoat) {
        wi = reflect(-wo, sampleGtr1(uDirection, p.clearcoatAlpha));
    } else if (w.transmission > 0.0f) {
        float uChoice = saturate((x - w.diffuse - w.specular - w.clearcoat) / w.transmission);
        wi = sampleDielectric(wo, vec3(uChoice, u.y, u.z), p.eta, p.alphaX, p.alphaY);
    }
    if (dot(wi, wi) <= 0.0f) return s;
    // A reflection strategy whose direction fell below the horizon has failed; it must not be
    // returned even where the dielectric's density is positive there, or the returned directions
    // would not follow pdfBsdf (the mixture's density counts each strategy only where it can land).
    if (x < w.diffuse + w.specular + w.clearcoat && wi.z <= 0.0f) return s;
    s.wi = wi;
    BsdfValue value = evalPdfBsdfVertex(p, v, wi);
    if (!(value.pdf > 0.0f)) return s;
    s.f = value.f;
    s.pdf = value.pdf;
    return s;
}

// The reflection part of the BSDF for wo, wi both above the surface.
FN vec3 evalBsdfReflection(BsdfParams p, vec3 wo, vec3 wi) {
    return evalBsdfReflectionVertex(p, makeBsdfVertex(p, wo), wi);
}

FN vec3 evalBsdf(BsdfParams p, vec3 wo, vec3 wi) {
    return evalBsdfVertex(p, makeBsdfVertex(p, wo), wi);
}

FN LobeProbabilities lobeProbabilities(BsdfParams p, vec3 wo) {
    return makeBsdfVertex(p, wo).lobes;
}

// The combined density of sampleBsdf, usable as the BSDF-side density of MIS.
FN float pdfBsdf(BsdfParams p, vec3 wo, vec3 wi) {
    return pdfBsdfVertex(p, makeBsdfVertex(p, wo), wi);
}

// Draws wi for wo: u.x picks the strategy (and is rescaled for the dielectric's own choice),
// (u.y, u.z) the direction. Returns the whole BSDF value and the combined density.
FN BsdfSample sampleBsdf(BsdfParams p, vec3 wo, vec3 u) {
    return sampleBsdfVertex(p, makeBsdfVertex(p, wo), u);
}

#endif  // PBR_SHARED_BSDF_GLSL
