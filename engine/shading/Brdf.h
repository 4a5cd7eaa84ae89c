#pragma once
// The glTF 2.0 metallic-roughness BRDF (glTF 2.0 specification, Appendix B.3.5) with
// KHR_materials_ior and KHR_materials_specular. GLSL twin: shaders/include/brdf.glsl.

#include "shading/BrdfTerms.h"
#include "shading/MaterialInputs.h"

namespace nacre::shading {

// The dielectric F0 from KHR_materials_ior and KHR_materials_specular ("Interaction with other
// extensions"): min(((ior - 1) / (ior + 1))^2 * specularColorFactor, 1). Valid for ior == 0 (f0 = 1,
// the specular-glossiness conversion) and ior >= 1, the values the extension allows.
vec3 dielectricF0FromIor(float ior, vec3 specularColorFactor);

// f(v, l) * max(N.L, 0): the radiance towards v that one punctual light of unit irradiance (measured
// perpendicular to l) adds. n, v, l are unit vectors, v and l pointing away from the surface.
//     metal      = F_Schlick(baseColor, 1) * V * D
//     dielectric = F_d * V * D + (1 - max_value(F_d)) * baseColor / pi,
//                  F_d = F_Schlick(specularWeight * dielectricF0, specularWeight)
//     f          = mix(dielectric, metal, metallic)
// Zero for l below the horizon; N.V is clamped to MIN_N_DOT_V; never NaN for unit inputs.
vec3 brdfTimesCosine(MaterialInputs m, vec3 n, vec3 v, vec3 l);

// brdfTimesCosine in two halves, for a point lit by several lights: what does not depend on the light,
// once (prepareBrdfPoint), then per light (brdfTimesCosineAt). brdfTimesCosine is exactly
// brdfTimesCosineAt(prepareBrdfPoint(m, n, v), l). Same struct, same field order, in brdf.glsl.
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
BrdfPoint prepareBrdfPoint(MaterialInputs m, vec3 n, vec3 v);
vec3 brdfTimesCosineAt(BrdfPoint p, vec3 l);

} // namespace nacre::shading
