#include "shading/Brdf.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/brdf.glsl.

vec3 dielectricF0FromIor(float ior, vec3 specularColorFactor) {
    float r = (ior - 1.0f) / (ior + 1.0f);
    return min(r * r * specularColorFactor, vec3(1.0f));
}

vec3 brdfTimesCosine(MaterialInputs m, vec3 n, vec3 v, vec3 l) {
    float NdotL = dot(n, l);
    if (NdotL <= 0.0f) return vec3(0.0f);
    NdotL = min(NdotL, 1.0f);
    float NdotV = clamp(dot(n, v), MIN_N_DOT_V, 1.0f);
    vec3 vPlusL = v + l;
    float vPlusLLength = length(vPlusL);
    vec3 h = vPlusLLength > MIN_HALF_VECTOR_LENGTH ? vPlusL / vPlusLLength : n;
    float NdotH = clamp(dot(n, h), 0.0f, 1.0f);
    float VdotH = clamp(dot(v, h), 0.0f, 1.0f);

    float alpha = alphaFromPerceptualRoughness(m.perceptualRoughness);
    float specular = V_SmithGGXCorrelated(NdotV, NdotL, alpha) * D_GGX(NdotH, alpha);

    vec3 dielectricFresnel = F_Schlick(m.specularWeight * m.dielectricF0, vec3(m.specularWeight), VdotH);
    vec3 metalFresnel = F_Schlick(m.baseColor, vec3(1.0f), VdotH);
    vec3 dielectricBrdf = dielectricFresnel * specular +
                          (1.0f - maxOfComponents(dielectricFresnel)) * diffuseLambert(m.baseColor);
    vec3 metalBrdf = metalFresnel * specular;
    return mix(dielectricBrdf, metalBrdf, clamp(m.metallic, 0.0f, 1.0f)) * NdotL;
}

} // namespace nacre::shading
