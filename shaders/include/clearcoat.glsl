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

// What the coat's lobe needs at a surface point whatever the light: the base's BrdfPoint of a
// colorless dielectric without a diffuse lobe (base color 0, F0 CLEARCOAT_F0, F90 1), whose
// brdfTimesCosineAt is then exactly F_c(V.H) V D (N_c.L): the coat's lobe is the base's specular lobe
// with the coat's roughness and normal, the same code.
struct CoatPoint {
    BrdfPoint lobe;            // on the coat's normal (its own normal map, or the geometric normal)
    float perceptualRoughness; // the coat's, for the prefiltered environment and the DFG table
    float weight;              // clearcoat factor x texture, in [0, 1]
    float baseWeight;          // 1 - weight F_c(N_c.V): what the base keeps under the coat
};

CoatPoint prepareCoatPoint(float clearcoat, float perceptualRoughness, vec3 n, vec3 v) {
    MaterialInputs coat;
    coat.baseColor = vec3(0.0f);
    coat.metallic = 0.0f;
    coat.perceptualRoughness = perceptualRoughness;
    coat.dielectricF0 = vec3(CLEARCOAT_F0);
    coat.specularWeight = 1.0f;
    CoatPoint c;
    c.lobe = prepareBrdfPoint(coat, n, v);
    c.perceptualRoughness = perceptualRoughness;
    c.weight = clamp(clearcoat, 0.0f, 1.0f);
    c.baseWeight = 1.0f - c.weight * clearcoatFresnel(c.lobe.NdotV);
    return c;
}

// The coat's lobe times the cosine for one light of unit irradiance: weight F_c(V.H) V D (N_c.L). Grey:
// the coat is a colorless dielectric.
float coatTimesCosineAt(CoatPoint c, vec3 l) {
    return c.weight * brdfTimesCosineAt(c.lobe, l).x;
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
