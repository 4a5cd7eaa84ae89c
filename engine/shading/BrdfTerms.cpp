#include "shading/BrdfTerms.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/brdf.glsl.

float alphaFromPerceptualRoughness(float perceptualRoughness) {
    float r = clamp(perceptualRoughness, MIN_PERCEPTUAL_ROUGHNESS, 1.0f);
    return r * r;
}

float D_GGX(float NdotH, float alpha) {
    float a = max(alpha, MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS);
    float a2 = a * a;
    float f = (NdotH * NdotH) * (a2 - 1.0f) + 1.0f;
    return a2 / (PI * f * f);
}

float V_SmithGGXCorrelated(float NdotV, float NdotL, float alpha) {
    float a2 = alpha * alpha;
    float GGXV = NdotL * sqrt(NdotV * NdotV * (1.0f - a2) + a2);
    float GGXL = NdotV * sqrt(NdotL * NdotL * (1.0f - a2) + a2);
    float GGX = GGXV + GGXL;
    return GGX > 0.0f ? 0.5f / GGX : 0.0f;
}

vec3 F_Schlick(vec3 f0, vec3 f90, float VdotH) {
    float x = clamp(1.0f - VdotH, 0.0f, 1.0f);
    float x2 = x * x;
    float x5 = x * x2 * x2;
    return f0 + (f90 - f0) * x5;
}

vec3 diffuseLambert(vec3 color) {
    return color / PI;
}

float maxOfComponents(vec3 c) {
    return max(max(c.x, c.y), c.z);
}

} // namespace nacre::shading
