// material.glsl — the Disney principled material, as stored in files and shown in the UI.
//
// | field          | range  | default | meaning (Burley 2012 sec. 5.1; Burley 2015 for transmission) |
// |----------------|--------|---------|---------------------------------------------------------|
// | baseColor      | [0,1]^3| .8,.8,.8| linear Rec.709 albedo (diffuse) or F0 (metal)           |
// | metallic       | [0,1]  | 0       | blend dielectric -> conductor                           |
// | roughness      | [0,1]  | 0.5     | perceptual; the GGX alpha is roughness^2                |
// | specular       | [0,1]  | 0.5     | dielectric F0 = 0.08 * specular (0.5 -> 0.04, ior 1.5)  |
// | specularTint   | [0,1]  | 0       | tints dielectric F0 toward the base hue                 |
// | anisotropic    | [0,1]  | 0       | GGX aspect = sqrt(1 - 0.9 anisotropic), along tangent   |
// | sheen          | [0,1]  | 0       | grazing retro-reflective lobe (cloth)                   |
// | sheenTint      | [0,1]  | 0.5     | tints sheen toward the base hue                         |
// | clearcoat      | [0,1]  | 0       | strength of a GTR1 coat with F0 = 0.04 over the base    |
// | clearcoatGloss | [0,1]  | 1       | coat alpha = mix(0.1, 0.001, clearcoatGloss)            |
// | subsurface     | [0,1]  | 0       | blend Burley diffuse -> Hanrahan-Krueger-like lobe      |
// | transmission   | [0,1]  | 0       | blend opaque -> rough dielectric BTDF (Walter 2007)     |
// | ior            | [1,3]  | 1.5     | index of refraction of the transmissive part            |
// | model          | 0 or 1 | 0       | MATERIAL_MODEL_DISNEY, or MATERIAL_MODEL_LAMBERT        |
//
// MATERIAL_MODEL_LAMBERT ignores everything but baseColor: f = baseColor / pi. It is the model of
// the white-furnace tests and of any user who wants the textbook diffuse surface.
#ifndef PBR_SHARED_MATERIAL_GLSL
#define PBR_SHARED_MATERIAL_GLSL

const int MATERIAL_MODEL_DISNEY = 0;
const int MATERIAL_MODEL_LAMBERT = 1;

struct Material {
    vec3 baseColor;
    float metallic;
    float roughness;
    float specular;
    float specularTint;
    float anisotropic;
    float sheen;
    float sheenTint;
    float clearcoat;
    float clearcoatGloss;
    float subsurface;
    float transmission;
    float ior;
    int model;
};

FN Material makeDefaultMaterial() {
    Material m;
    m.baseColor = vec3(0.8f, 0.8f, 0.8f);
    m.metallic = 0.0f;
    m.roughness = 0.5f;
    m.specular = 0.5f;
    m.specularTint = 0.0f;
    m.anisotropic = 0.0f;
    m.sheen = 0.0f;
    m.sheenTint = 0.5f;
    m.clearcoat = 0.0f;
    m.clearcoatGloss = 1.0f;
    m.subsurface = 0.0f;
    m.transmission = 0.0f;
    m.ior = 1.5f;
    m.model = MATERIAL_MODEL_DISNEY;
    return m;
}

#endif  // PBR_SHARED_MATERIAL_GLSL
