// The glTF 2.0 metallic-roughness BRDF (glTF 2.0 specification, Appendix B) with KHR_materials_ior
// and KHR_materials_specular, as the Khronos glTF Sample Viewer evaluates it (brdf.glsl, pbr.frag).
// The CPU twin is engine/shading/BrdfTerms.cpp and Brdf.cpp: every function body here is the same
// text (shading_glsl_tests checks it); docs/shading.md derives each formula and clamp.
#ifndef NACRE_BRDF_GLSL
#define NACRE_BRDF_GLSL

#ifndef NACRE_CONSTANTS_GLSL
#define NACRE_CONSTANTS_GLSL
#include "include/constants.glsl"
#endif

// What the BRDF needs to know about a surface point (engine/shading/MaterialInputs.h, same fields).
struct MaterialInputs {
    vec3 baseColor;            // linear RGB; the F0 of metals, the albedo of dielectrics
    float metallic;
    float perceptualRoughness;
    vec3 dielectricF0;         // dielectricF0FromIor(ior, specularColor); 0.04 for ior 1.5
    float specularWeight;      // KHR_materials_specular specularFactor * specularTexture.a
};

// ---- Terms (Appendix B) ----------------------------------------------------------------------------
// alphaFromPerceptualRoughness: alpha = r^2, r clamped to [MIN_PERCEPTUAL_ROUGHNESS, 1].
// D_GGX: Trowbridge-Reitz, alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2) (Walter et al. 2007 eq. 33).
// V_SmithGGXCorrelated: height-correlated Smith G2 / (4 N.L N.V) (Heitz 2014, JCGT 3(2)).
// F_Schlick: f0 + (f90 - f0) (1 - V.H)^5 (Schlick 1994 eq. 15).
// diffuseLambert: color / pi.

float alphaFromPerceptualRoughness(float perceptualRoughness) {
    float r = clamp(perceptualRoughness, MIN_PERCEPTUAL_ROUGHNESS, 1.0f);
    return r * r;
}

float D_GGX(float NdotH, float alpha) {
    float a = max(alpha, MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS);
    float a2 = a * a;
    float f = (NdotH * NdotH) * (a2 - 1.0f) + 1.0f;
    return a2 / (PI * f * f);
}

float V_SmithGGXCorrelated(float NdotV, float NdotL, float alpha) {
    float a2 = alpha * alpha;
    float GGXV = NdotL * sqrt(NdotV * NdotV * (1.0f - a2) + a2);
    float GGXL = NdotV * sqrt(NdotL * NdotL * (1.0f - a2) + a2);
    float GGX = GGXV + GGXL;
    return GGX > 0.0f ? 0.5f / GGX : 0.0f;
}

vec3 F_Schlick(vec3 f0, vec3 f90, float VdotH) {
    float x = clamp(1.0f - VdotH, 0.0f, 1.0f);
    float x2 = x * x;
    float x5 = x * x2 * x2;
    return f0 + (f90 - f0) * x5;
}

vec3 diffuseLambert(vec3 color) {
    return color / PI;
}

float maxOfComponents(vec3 c) {
    return max(max(c.x, c.y), c.z);
}

// ---- The material (Appendix B.3.5, KHR_materials_specular "Implementation") -------------------------
// dielectricF0FromIor: min(((ior - 1) / (ior + 1))^2 * specularColorFactor, 1).
// brdfTimesCosine: f(v, l) * max(N.L, 0), the radiance one punctual light of unit irradiance adds:
//     metal      = F_Schlick(baseColor, 1) * V * D
//     dielectric = F_d * V * D + (1 - max_value(F_d)) * baseColor / pi,
//                  F_d = F_Schlick(specularWeight * dielectricF0, specularWeight)
//     f          = mix(dielectric, metal, metallic)

vec3 dielectricF0FromIor(float ior, vec3 specularColorFactor) {
    float r = (ior - 1.0f) / (ior + 1.0f);
    return min(r * r * specularColorFactor, vec3(1.0f));
}

// What brdfTimesCosine needs at a surface point whatever the light: the view's half of
// V_SmithGGXCorrelated, both alphas, the two Fresnel ends, the Lambert term. prepareBrdfPoint computes
// it once per pixel, so that a pixel reached by many lights pays only the light's half per light
// (docs/shading.md §2.6; on llvmpipe this took the 4096-light frame's lighting pass from 72 to 68 ms).
struct BrdfPoint {
    vec3 n;
    vec3 v;
    float NdotVUnclamped; // N.V
    float NdotV;          // clamped to [MIN_N_DOT_V, 1]
    float alphaV2;        // alpha^2 in V_SmithGGXCorrelated
    float lambdaV;        // sqrt(NdotV^2 (1 - alpha^2) + alpha^2): V_SmithGGXCorrelated's GGXV / NdotL
    float alphaD2;        // alpha^2 in D_GGX (alpha clamped as D_GGX clamps it)
    vec3 dielectricF0;    // specularWeight * dielectricF0
    float dielectricF90;  // specularWeight
    vec3 specularF0;      // mix(dielectricF0, baseColor, metallic): both lobes' Fresnel in one
    vec3 specularF90;     // mix(dielectricF90, 1, metallic), grey (KHR_materials_iridescence colors it)
    vec3 diffuse;         // (1 - metallic) diffuseLambert(baseColor)
};

BrdfPoint prepareBrdfPoint(MaterialInputs m, vec3 n, vec3 v) {
    BrdfPoint p;
    p.n = n;
    p.v = v;
    p.NdotVUnclamped = dot(n, v);
    p.NdotV = clamp(p.NdotVUnclamped, MIN_N_DOT_V, 1.0f);
    float alpha = alphaFromPerceptualRoughness(m.perceptualRoughness);
    p.alphaV2 = alpha * alpha;
    p.lambdaV = sqrt(p.NdotV * p.NdotV * (1.0f - p.alphaV2) + p.alphaV2);
    float alphaD = max(alpha, MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS);
    p.alphaD2 = alphaD * alphaD;
    p.dielectricF0 = m.specularWeight * m.dielectricF0;
    p.dielectricF90 = m.specularWeight;
    float metallic = clamp(m.metallic, 0.0f, 1.0f);
    p.specularF0 = mix(p.dielectricF0, m.baseColor, metallic);
    p.specularF90 = vec3(mix(p.dielectricF90, 1.0f, metallic));
    p.diffuse = (1.0f - metallic) * diffuseLambert(m.baseColor);
    return p;
}

// The light's half: V_SmithGGXCorrelated * D_GGX as one quotient (0.5 alpha^2 / (GGX pi f^2)), one
// Schlick weight (1 - V.H)^5 for both Fresnel terms, and the mix of the dielectric and metal lobes
// folded into the point's Fresnel ends and diffuse weight: mix(F_d s + (1 - max F_d) c/pi, F_m s, m)
// = F(mix(F0_d, F0_m, m), mix(F90_d, 1, m)) s + (1 - max F_d) (1 - m) c/pi, with s = V D; and no half
// vector formed: N.H = (N.V + N.L) / |v + l|, V.H = (1 + V.L) / |v + l| = |v + l| / 2 for unit v and l.
// The same terms as above, fewer operations per light (docs/shading.md §5). The division by |v + l|
// stays: a multiplication by its reciprocal rounded the sharpest lobe's peak upwards (the white
// furnace of a roughness-0.05 metal at 1.013).
vec3 brdfTimesCosineAt(BrdfPoint p, vec3 l) {
    float NdotLUnclamped = dot(p.n, l);
    float NdotL = clamp(NdotLUnclamped, 0.0f, 1.0f);
    vec3 vPlusL = p.v + l;
    float vPlusLLength = length(vPlusL);
    bool hasHalfVector = vPlusLLength > MIN_HALF_VECTOR_LENGTH;
    float NdotH =
        clamp(hasHalfVector ? (p.NdotVUnclamped + NdotLUnclamped) / vPlusLLength : 1.0f, 0.0f, 1.0f);
    float VdotH = clamp(hasHalfVector ? 0.5f * vPlusLLength : p.NdotVUnclamped, 0.0f, 1.0f);

    float GGX = NdotL * p.lambdaV + p.NdotV * sqrt(NdotL * NdotL * (1.0f - p.alphaV2) + p.alphaV2);
    float f = (NdotH * NdotH) * (p.alphaD2 - 1.0f) + 1.0f;
    float specular = GGX > 0.0f ? 0.5f * p.alphaD2 / (GGX * PI * f * f) : 0.0f;

    float x = clamp(1.0f - VdotH, 0.0f, 1.0f);
    float x2 = x * x;
    float x5 = x * x2 * x2;
    vec3 dielectricFresnel = p.dielectricF0 + (p.dielectricF90 - p.dielectricF0) * x5;
    vec3 fresnel = p.specularF0 + (p.specularF90 - p.specularF0) * x5;
    vec3 brdf = fresnel * specular + (1.0f - maxOfComponents(dielectricFresnel)) * p.diffuse;
    return NdotLUnclamped > 0.0f ? brdf * NdotL : vec3(0.0f);
}

vec3 brdfTimesCosine(MaterialInputs m, vec3 n, vec3 v, vec3 l) {
    return brdfTimesCosineAt(prepareBrdfPoint(m, n, v), l);
}

#endif  // NACRE_BRDF_GLSL
