#ifndef NACRE_CLEARCOAT_GLSL
#define NACRE_CLEARCOAT_GLSL
// KHR_materials_clearcoat: a thin dielectric coat (ior 1.5) over the glTF material, with its own
// roughness and normal. The extension's layering (its README, "Implementation"):
//     coated = mix(base, coat, clearcoat * F_c(N_c . V))           (fresnel_coat)
// i.e. everything under the coat, the base's BRDF, its environment term and its emission ("the
// emission is darkened by the Fresnel term"), is multiplied by 1 - clearcoat F_c(N_c.V), and the coat
// adds its own specular lobe, weighted by clearcoat. The lobe is GGX with the height-correlated Smith
// term, as the base's, and its Fresnel is taken at V.H, as the Khronos Sample Viewer does
// (getPunctualRadianceClearCoat: F_Schlick(f0, f90, VdotH) V D N.L); the README's pseudo-code writes the
// same mix with F at N.V folded into the weight (the two agree at normal incidence; docs/shading.md).
// CPU twin: engine/shading/Clearcoat.cpp (same text).
#include "include/brdf.glsl"

// F_Schlick(CLEARCOAT_F0, 1, cosine): the coat's Fresnel reflectance.
float clearcoatFresnel(float cosine) {
    float x = clamp(1.0f - cosine, 0.0f, 1.0f);
    float x2 = x * x;
    return CLEARCOAT_F0 + (1.0f - CLEARCOAT_F0) * (x2 * x2 * x);
}

// What the coat's lobe needs at a surface point whatever the light, as BrdfPoint for the base.
struct CoatPoint {
    vec3 n;               // the coat's normal (its own normal map, or the geometric normal)
    vec3 v;
    float NdotVUnclamped; // N_c.V
    float NdotV;          // clamped to [MIN_N_DOT_V, 1]
    float alphaV2;        // the coat's alpha^2 in V_SmithGGXCorrelated
    float lambdaV;        // sqrt(NdotV^2 (1 - alpha^2) + alpha^2)
    float alphaD2;        // the coat's alpha^2 in D_GGX (clamped as D_GGX clamps it)
    float perceptualRoughness; // the coat's, for the prefiltered environment and the DFG table
    float weight;         // clearcoat factor x texture, in [0, 1]
    float baseWeight;     // 1 - weight F_c(N_c.V): what the base keeps under the coat
};

CoatPoint prepareCoatPoint(float clearcoat, float perceptualRoughness, vec3 n, vec3 v) {
    CoatPoint c;
    c.n = n;
    c.v = v;
    c.NdotVUnclamped = dot(n, v);
    c.NdotV = clamp(c.NdotVUnclamped, MIN_N_DOT_V, 1.0f);
    float alpha = alphaFromPerceptualRoughness(perceptualRoughness);
    c.alphaV2 = alpha * alpha;
    c.lambdaV = sqrt(c.NdotV * c.NdotV * (1.0f - c.alphaV2) + c.alphaV2);
    float alphaD = max(alpha, MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS);
    c.alphaD2 = alphaD * alphaD;
    c.perceptualRoughness = perceptualRoughness;
    c.weight = clamp(clearcoat, 0.0f, 1.0f);
    c.baseWeight = 1.0f - c.weight * clearcoatFresnel(c.NdotV);
    return c;
}

// The coat's lobe times the cosine for one light of unit irradiance: weight F_c(V.H) V D (N_c.L), in
// the same operations as brdfTimesCosineAt's specular half. Grey: the coat is a colorless dielectric.
float coatTimesCosineAt(CoatPoint c, vec3 l) {
    float NdotLUnclamped = dot(c.n, l);
    float NdotL = clamp(NdotLUnclamped, 0.0f, 1.0f);
    vec3 vPlusL = c.v + l;
    float vPlusLLength = length(vPlusL);
    bool hasHalfVector = vPlusLLength > MIN_HALF_VECTOR_LENGTH;
    float NdotH =
        clamp(hasHalfVector ? (c.NdotVUnclamped + NdotLUnclamped) / vPlusLLength : 1.0f, 0.0f, 1.0f);
    float VdotH = clamp(hasHalfVector ? 0.5f * vPlusLLength : c.NdotVUnclamped, 0.0f, 1.0f);
    float GGX = NdotL * c.lambdaV + c.NdotV * sqrt(NdotL * NdotL * (1.0f - c.alphaV2) + c.alphaV2);
    float f = (NdotH * NdotH) * (c.alphaD2 - 1.0f) + 1.0f;
    float specular = GGX > 0.0f ? 0.5f * c.alphaD2 / (GGX * PI * f * f) : 0.0f;
    return NdotLUnclamped > 0.0f ? c.weight * clearcoatFresnel(VdotH) * specular * NdotL : 0.0f;
}

// The coated response to one light: the base's under the coat, plus the coat's lobe.
vec3 coatedBrdfTimesCosineAt(BrdfPoint p, CoatPoint c, vec3 l) {
    return brdfTimesCosineAt(p, l) * c.baseWeight + vec3(coatTimesCosineAt(c, l));
}

// The coat's share of the environment light (split sum, as ibl.glsl's): the radiance prefiltered at the
// coat's roughness around its reflection, times its directional albedo F0 A + F90 B (the DFG table at
// N_c.V and the coat's roughness), times the weight.
vec3 coatEnvironmentTimesBrdf(CoatPoint c, vec3 prefilteredRadiance, vec2 dfg) {
    return prefilteredRadiance * (c.weight * (CLEARCOAT_F0 * dfg.x + dfg.y));
}

#endif  // NACRE_CLEARCOAT_GLSL
