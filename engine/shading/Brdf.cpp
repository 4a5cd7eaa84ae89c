#include "shading/Brdf.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/brdf.glsl.

vec3 dielectricF0FromIor(float ior, vec3 specularColorFactor) {
    float r = (ior - 1.0f) / (ior + 1.0f);
    return min(r * r * specularColorFactor, vec3(1.0f));
}

BrdfPoint prepareBrdfPoint(MaterialInputs m, vec3 n, vec3 v) {
    BrdfPoint p;
    p.n = n;
    p.v = v;
    p.NdotV = clamp(dot(n, v), MIN_N_DOT_V, 1.0f);
    float alpha = alphaFromPerceptualRoughness(m.perceptualRoughness);
    p.alphaV2 = alpha * alpha;
    p.lambdaV = sqrt(p.NdotV * p.NdotV * (1.0f - p.alphaV2) + p.alphaV2);
    float alphaD = max(alpha, MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS);
    p.alphaD2 = alphaD * alphaD;
    p.dielectricF0 = m.specularWeight * m.dielectricF0;
    p.dielectricF90 = m.specularWeight;
    p.metalF0 = m.baseColor;
    p.lambert = diffuseLambert(m.baseColor);
    p.metallic = clamp(m.metallic, 0.0f, 1.0f);
    return p;
}

vec3 brdfTimesCosineAt(BrdfPoint p, vec3 l) {
    float NdotL = dot(p.n, l);
    if (NdotL <= 0.0f) return vec3(0.0f);
    NdotL = min(NdotL, 1.0f);
    vec3 vPlusL = p.v + l;
    float vPlusLLength = length(vPlusL);
    vec3 h = vPlusLLength > MIN_HALF_VECTOR_LENGTH ? vPlusL / vPlusLLength : p.n;
    float NdotH = clamp(dot(p.n, h), 0.0f, 1.0f);
    float VdotH = clamp(dot(p.v, h), 0.0f, 1.0f);

    float GGX = NdotL * p.lambdaV + p.NdotV * sqrt(NdotL * NdotL * (1.0f - p.alphaV2) + p.alphaV2);
    float f = (NdotH * NdotH) * (p.alphaD2 - 1.0f) + 1.0f;
    float specular = GGX > 0.0f ? 0.5f * p.alphaD2 / (GGX * PI * f * f) : 0.0f;

    float x = clamp(1.0f - VdotH, 0.0f, 1.0f);
    float x2 = x * x;
    float x5 = x * x2 * x2;
    vec3 dielectricFresnel = p.dielectricF0 + (p.dielectricF90 - p.dielectricF0) * x5;
    vec3 metalFresnel = p.metalF0 + (1.0f - p.metalF0) * x5;
    vec3 dielectricBrdf =
        dielectricFresnel * specular + (1.0f - maxOfComponents(dielectricFresnel)) * p.lambert;
    vec3 metalBrdf = metalFresnel * specular;
    return mix(dielectricBrdf, metalBrdf, p.metallic) * NdotL;
}

vec3 brdfTimesCosine(MaterialInputs m, vec3 n, vec3 v, vec3 l) {
    return brdfTimesCosineAt(prepareBrdfPoint(m, n, v), l);
}

} // namespace nacre::shading
