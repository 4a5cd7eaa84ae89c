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

} // namespace nacre::shading
