#ifndef NACRE_SHEEN_GLSL
#define NACRE_SHEEN_GLSL
// KHR_materials_sheen: a layer of fibres over the glTF material (cloth, velvet), a specular lobe
// towards grazing angles with its own color and roughness, on the base's normal. The extension's
// layering (its README, "Albedo-scaling technique"), as the Khronos Sample Viewer evaluates it
// (pbr.frag, "Layer blending"; punctual.glsl):
//     sheen_layer = sheen_brdf + base * min(1 - max3(sheenColor) E(N.V), 1 - max3(sheenColor) E(N.L))
// with E(mu, r) the sheen lobe's directional albedo (sheen color 1): the base keeps what the fibres do
// not reflect, so the layer reflects no more than the base alone would (a white-furnace bound,
// tests/shading/SheenTest.cpp). The environment light and the emission are scaled by the view's term
// alone, 1 - max3(sheenColor) E(N.V).
//     sheen_brdf = sheenColor D_Charlie V_Sheen
// D_Charlie: Estevez and Kulla 2017, "Production Friendly Microfacet Sheen BRDF" (eq. 2); V_Sheen: their
// fitted shadowing (section 3: the lambda curve of two interpolated five-coefficient fits, and the
// terminator softening), both as the extension and the Sample Viewer give them.
// CPU twin: engine/shading/Sheen.cpp (same text). The albedo E is a table (sheen_albedo.glsl).
#include "include/brdf.glsl"

// D_Charlie: (2 + 1/alpha) sin(theta_h)^(1/alpha) / (2 pi), alpha = sheen roughness^2 (the roughness
// clamped to [MIN_SHEEN_ROUGHNESS, 1] by prepareSheenPoint).
float D_Charlie(float NdotH, float alpha) {
    float invAlpha = 1.0f / alpha;
    float sin2h = max(1.0f - NdotH * NdotH, 0.0f);
    return (2.0f + invAlpha) * pow(sin2h, 0.5f * invAlpha) / (2.0f * PI);
}

// Estevez and Kulla's L(x): a / (1 + b x^c) + d x + e, the five coefficients interpolated between their
// fits at alpha = 0 and alpha = 1 by (1 - alpha)^2 (their Table 1).
float lambdaSheenNumericHelper(float x, float alpha) {
    float t = (1.0f - alpha) * (1.0f - alpha);
    float a = mix(21.5473f, 25.3245f, t);
    float b = mix(3.82987f, 3.32435f, t);
    float c = mix(0.19823f, 0.16801f, t);
    float d = mix(-1.97760f, -1.27393f, t);
    float e = mix(-4.32054f, -4.85967f, t);
    return a / (1.0f + b * pow(x, c)) + d * x + e;
}

// Lambda(cos theta) = exp(L(cos theta)) below cos theta = 0.5, and exp(2 L(0.5) - L(1 - cos theta))
// above it (their eq. 3: the fit mirrored so that Lambda is smooth and stays small towards the normal).
// One L evaluated, at the argument the branch takes; fitAtHalf = L(0.5), once per pixel (SheenPoint).
float lambdaSheen(float cosTheta, float alpha, float fitAtHalf) {
    bool nearHorizon = abs(cosTheta) < 0.5f;
    float fit = lambdaSheenNumericHelper(nearHorizon ? cosTheta : 1.0f - cosTheta, alpha);
    return exp(nearHorizon ? fit : 2.0f * fitAtHalf - fit);
}

// The visibility 1 / ((1 + Lambda(N.V) + Lambda(N.L)) 4 N.V N.L), clamped to [0, 1] as the Sample
// Viewer clamps it (it would grow without bound at grazing N.L; times N.L the lobe then vanishes
// there). lambdaV: Lambda(N.V), computed once per pixel.
float V_Sheen(float NdotV, float NdotL, float lambdaV, float lambdaL) {
    return clamp(1.0f / ((1.0f + lambdaV + lambdaL) * (4.0f * NdotV * NdotL)), 0.0f, 1.0f);
}

// What the sheen needs at a surface point whatever the light. The lobe uses the base's normal and view
// (the BrdfPoint); albedoV is E(N.V, roughness), looked up by the caller (sheenAlbedo).
struct SheenPoint {
    vec3 color;       // sheen color factor x texture, linear, in [0, 1]
    float roughness;  // clamped to [MIN_SHEEN_ROUGHNESS, 1]: the albedo table's row
    float alpha;      // roughness^2
    float fitAtHalf;  // lambdaSheenNumericHelper(0.5, alpha)
    float lambdaV;    // lambdaSheen(N.V)
    float maxColor;   // max3(color): how much of the base the fibres take
    float albedoV;    // E(N.V, roughness)
    float baseWeight; // 1 - maxColor albedoV: what the base keeps towards the eye
};

SheenPoint prepareSheenPoint(vec3 color, float roughness, BrdfPoint p, float albedoV) {
    SheenPoint s;
    s.color = clamp(color, 0.0f, 1.0f);
    s.roughness = clamp(roughness, MIN_SHEEN_ROUGHNESS, 1.0f);
    s.alpha = s.roughness * s.roughness;
    s.fitAtHalf = lambdaSheenNumericHelper(0.5f, s.alpha);
    s.lambdaV = lambdaSheen(p.NdotV, s.alpha, s.fitAtHalf);
    s.maxColor = maxOfComponents(s.color);
    s.albedoV = albedoV;
    s.baseWeight = 1.0f - s.maxColor * albedoV;
    return s;
}

// The sheen lobe times N.L for one light of unit irradiance: color D_Charlie V_Sheen N.L, 0 below the
// horizon. N.H without a half vector, as brdfTimesCosineAt forms it.
vec3 sheenTimesCosineAt(SheenPoint s, BrdfPoint p, vec3 l) {
    float NdotLUnclamped = dot(p.n, l);
    float NdotL = clamp(NdotLUnclamped, 0.0f, 1.0f);
    float vPlusLLength = length(p.v + l);
    float NdotH = clamp(
        vPlusLLength > MIN_HALF_VECTOR_LENGTH ? (p.NdotVUnclamped + NdotLUnclamped) / vPlusLLength : 1.0f,
        0.0f, 1.0f);
    float lobe = D_Charlie(NdotH, s.alpha) *
                 V_Sheen(p.NdotV, NdotL, s.lambdaV, lambdaSheen(NdotL, s.alpha, s.fitAtHalf)) * NdotL;
    return NdotLUnclamped > 0.0f ? s.color * lobe : vec3(0.0f);
}

// What the base keeps under the sheen for one light: min(1 - maxColor E(N.V), 1 - maxColor E(N.L)),
// albedoL = E(N.L, roughness) (the extension's reciprocal form, as the Sample Viewer takes it).
float sheenBaseWeightAt(SheenPoint s, float albedoL) {
    return min(s.baseWeight, 1.0f - s.maxColor * albedoL);
}

// The sheened response to one light: the base's under the sheen, plus the sheen's lobe.
vec3 sheenedBrdfTimesCosineAt(BrdfPoint p, SheenPoint s, vec3 l, float albedoL) {
    return brdfTimesCosineAt(p, l) * sheenBaseWeightAt(s, albedoL) + sheenTimesCosineAt(s, p, l);
}

// The sheen's share of the environment light, split sum: the radiance prefiltered around the reflection
// times the lobe's directional albedo, color E(N.V). Filament's cloth and sheen IBL does the same with
// its GGX-prefiltered cube read at the sheen roughness (light_indirect.fs, evaluateSheenIBL), as does
// environment_light.glsl; the Sample Viewer prefilters a second cube with the Charlie lobe.
vec3 sheenEnvironmentTimesBrdf(SheenPoint s, vec3 prefilteredRadiance) {
    return prefilteredRadiance * s.color * s.albedoV;
}

#endif  // NACRE_SHEEN_GLSL
