#pragma once
// KHR_materials_anisotropy: the base's GGX lobe stretched along a direction t in the surface plane,
// alpha_t = mix(alpha, 1, strength^2) along t and alpha_b = alpha across it (Burley 2012's anisotropic
// D, Heitz 2014's anisotropic height-correlated Smith V), as the extension and the Khronos Sample
// Viewer give them; at strength 0 it is the isotropic BRDF of Brdf.h. The environment's reflection is
// read around a bent normal. GLSL twin: shaders/include/anisotropy.glsl (same text; docs/shading.md).

#include "shading/Brdf.h"

namespace nacre::shading {

float D_GGX_anisotropic(float NdotH, float TdotH, float BdotH, float alphaT, float alphaB);

// Same struct, same field order, in anisotropy.glsl.
struct AnisotropyPoint {
    vec3 t;         // the anisotropy direction (unit, in the surface plane)
    vec3 b;         // n x t
    float strength; // in [0, 1]
    float alphaT;   // mix(alpha, 1, strength^2)
    float alphaB;   // alpha
    float lambdaV;  // |(alphaT T.V, alphaB B.V, N.V)|
};
// p: the base's point (normal, view, N.V); direction: unit, perpendicular to p.n.
AnisotropyPoint prepareAnisotropyPoint(vec3 direction, float strength, float perceptualRoughness,
                                       BrdfPoint p);

// brdfTimesCosineAt with the anisotropic D and V.
vec3 anisotropicBrdfTimesCosineAt(BrdfPoint p, AnisotropyPoint a, vec3 l);
// The normal the prefiltered environment is read around: n bent towards the plane of n and t.
vec3 anisotropicBentNormal(AnisotropyPoint a, BrdfPoint p, float perceptualRoughness);

} // namespace nacre::shading
