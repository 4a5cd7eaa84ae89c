#pragma once
// KHR_materials_clearcoat: a thin colorless dielectric coat (ior 1.5) over the glTF material, with its
// own roughness and normal. Everything under the coat (the base's BRDF, environment and emission) is
// multiplied by 1 - clearcoat F_c(N_c.V), and the coat adds its own GGX lobe, weight F_c(V.H) V D
// (N_c.L) (the extension's fresnel_coat; the lobe's Fresnel at V.H as the Khronos Sample Viewer takes
// it). GLSL twin: shaders/include/clearcoat.glsl (same text; docs/shading.md §5).

#include "shading/Brdf.h"

namespace nacre::shading {

// F_Schlick(CLEARCOAT_F0, 1, cosine).
float clearcoatFresnel(float cosine);

// Same struct, same field order, in clearcoat.glsl: the coat's lobe is the base's BrdfPoint of a
// colorless dielectric without a diffuse lobe (F0 CLEARCOAT_F0, F90 1, base color 0).
struct CoatPoint {
    BrdfPoint lobe;
    float perceptualRoughness;
    float weight;     // clearcoat factor x texture, in [0, 1]
    float baseWeight; // 1 - weight F_c(N_c.V)
};
CoatPoint prepareCoatPoint(float clearcoat, float perceptualRoughness, vec3 n, vec3 v);

// The coat's lobe times N_c.L for one light of unit irradiance (0 below the coat's horizon).
float coatTimesCosineAt(CoatPoint c, vec3 l);
// brdfTimesCosineAt(p, l) baseWeight + coatTimesCosineAt(c, l).
vec3 coatedBrdfTimesCosineAt(BrdfPoint p, CoatPoint c, vec3 l);
// The coat's environment term: prefiltered radiance x weight (F0 A + B).
vec3 coatEnvironmentTimesBrdf(CoatPoint c, vec3 prefilteredRadiance, vec2 dfg);

} // namespace nacre::shading
