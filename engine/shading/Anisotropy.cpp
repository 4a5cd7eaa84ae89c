#include "shading/Anisotropy.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/anisotropy.glsl.

float D_GGX_anisotropic(float NdotH, float TdotH, float BdotH, float alphaT, float alphaB) {
    float a2 = alphaT * alphaB;
    vec3 f = vec3(alphaB * TdotH, alphaT * BdotH, a2 * NdotH);
    float w2 = a2 / dot(f, f);
    return a2 * w2 * w2 / PI;
}

AnisotropyPoint prepareAnisotropyPoint(vec3 direction, float strength, float perceptualRoughness,
                                       BrdfPoint p) {
    AnisotropyPoint a;
    a.t = direction;
    a.b = cross(p.n, direction);
    a.strength = clamp(strength, 0.0f, 1.0f);
    float alpha = alphaFromPerceptualRoughness(perceptualRoughness);
    a.alphaT = mix(alpha, 1.0f, a.strength * a.strength);
    a.alphaB = alpha;
    a.lambdaV = length(vec3(a.alphaT * dot(a.t, p.v), a.alphaB * dot(a.b, p.v), p.NdotV));
    return a;
}

// brdfTimesCosineAt with the specular lobe's D and V anisotropic: F V D + (1 - max F_d) diffuse, times
// N.L (0 below the horizon). The half vector is formed: T.H and B.H need it.
vec3 anisotropicBrdfTimesCosineAt(BrdfPoint p, AnisotropyPoint a, vec3 l) {
    float NdotLUnclamped = dot(p.n, l);
    float NdotL = clamp(NdotLUnclamped, 0.0f, 1.0f);
    vec3 vPlusL = p.v + l;
    float vPlusLLength = length(vPlusL);
    vec3 h = vPlusLLength > MIN_HALF_VECTOR_LENGTH ? vPlusL / vPlusLLength : p.n;
    float NdotH = clamp(dot(p.n, h), 0.0f, 1.0f);
    float VdotH = clamp(dot(p.v, h), 0.0f, 1.0f);

    float GGXV = NdotL * a.lambdaV;
    float GGXL = p.NdotV * length(vec3(a.alphaT * dot(a.t, l), a.alphaB * dot(a.b, l), NdotL));
    float visibility = GGXV + GGXL > 0.0f ? 0.5f / (GGXV + GGXL) : 0.0f;
    float specular = visibility * D_GGX_anisotropic(NdotH, dot(a.t, h), dot(a.b, h), a.alphaT, a.alphaB);

    float x = clamp(1.0f - VdotH, 0.0f, 1.0f);
    float x2 = x * x;
    float x5 = x * x2 * x2;
    vec3 dielectricFresnel = p.dielectricF0 + (p.dielectricF90 - p.dielectricF0) * x5;
    vec3 fresnel = p.specularF0 + (p.specularF90 - p.specularF0) * x5;
    vec3 brdf = fresnel * specular + (1.0f - maxOfComponents(dielectricFresnel)) * p.diffuse;
    return NdotLUnclamped > 0.0f ? brdf * NdotL : vec3(0.0f);
}

// The normal the environment's prefiltered reflection is read around (the Sample Viewer's
// getIBLRadianceAnisotropy, Filament's bent reflection vector after McAuley 2015): n bent towards
// cross(cross(b, v), b), the view direction's part in the plane of n and t (the plane the stretched
// lobe spreads in), by 1 - (1 - strength (1 - perceptual roughness))^4.
vec3 anisotropicBentNormal(AnisotropyPoint a, BrdfPoint p, float perceptualRoughness) {
    vec3 anisotropicTangent = cross(a.b, p.v);
    vec3 anisotropicNormal = cross(anisotropicTangent, a.b);
    float bend = 1.0f - a.strength * (1.0f - perceptualRoughness);
    float bend2 = bend * bend;
    vec3 bent = mix(anisotropicNormal, p.n, bend2 * bend2);
    float bentLength = length(bent);
    return bentLength > MIN_HALF_VECTOR_LENGTH ? bent / bentLength : p.n;
}

} // namespace nacre::shading
