#pragma once
// KHR_materials_sheen: a layer of fibres over the glTF material, a lobe towards grazing angles with its
// own color and roughness on the base's normal (Charlie distribution and the fitted visibility of
// Estevez and Kulla 2017, as the extension and the Khronos Sample Viewer give them). The base under it
// is scaled by min(1 - max3(sheenColor) E(N.V), 1 - max3(sheenColor) E(N.L)), E the lobe's directional
// albedo (SheenAlbedo.h); the environment light and the emission by the view's term alone.
// GLSL twin: shaders/include/sheen.glsl (same text; docs/shading.md §6).

#include "shading/Brdf.h"

namespace nacre::shading {

// (2 + 1/alpha) sin(theta_h)^(1/alpha) / (2 pi).
float D_Charlie(float NdotH, float alpha);
// Estevez and Kulla's L(x) and Lambda(cos theta).
float lambdaSheenNumericHelper(float x, float alpha);
float lambdaSheen(float cosTheta, float alpha, float fitAtHalf); // fitAtHalf: the helper at 0.5
// 1 / ((1 + Lambda(N.V) + Lambda(N.L)) 4 N.V N.L), clamped to [0, 1].
float V_Sheen(float NdotV, float NdotL, float lambdaV, float lambdaL);

// Same struct, same field order, in sheen.glsl.
struct SheenPoint {
    vec3 color;       // sheen color factor x texture, linear, in [0, 1]
    float roughness;  // clamped to [MIN_SHEEN_ROUGHNESS, 1]
    float alpha;      // roughness^2
    float fitAtHalf;  // lambdaSheenNumericHelper(0.5, alpha)
    float lambdaV;    // lambdaSheen(N.V)
    float maxColor;   // max3(color)
    float albedoV;    // E(N.V, roughness)
    float baseWeight; // 1 - maxColor albedoV
};
// p: the base's point (its normal, view and N.V); albedoV: sheenAlbedo(p.NdotV, roughness).
SheenPoint prepareSheenPoint(vec3 color, float roughness, BrdfPoint p, float albedoV);

// color D_Charlie V_Sheen N.L for one light of unit irradiance (0 below the horizon).
vec3 sheenTimesCosineAt(SheenPoint s, BrdfPoint p, vec3 l);
// min(baseWeight, 1 - maxColor albedoL), albedoL = E(N.L, roughness).
float sheenBaseWeightAt(SheenPoint s, float albedoL);
// brdfTimesCosineAt(p, l) sheenBaseWeightAt(s, albedoL) + sheenTimesCosineAt(s, p, l).
vec3 sheenedBrdfTimesCosineAt(BrdfPoint p, SheenPoint s, vec3 l, float albedoL);
// The environment's sheen term: prefiltered radiance x color x albedoV.
vec3 sheenEnvironmentTimesBrdf(SheenPoint s, vec3 prefilteredRadiance);

} // namespace nacre::shading
