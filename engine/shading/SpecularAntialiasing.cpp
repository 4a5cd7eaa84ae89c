#include "shading/SpecularAntialiasing.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/specular_aa.glsl.

float geometricRoughnessKernel(vec3 dndx, vec3 dndy) {
    float variance = SPECULAR_AA_PIXEL_VARIANCE * (dot(dndx, dndx) + dot(dndy, dndy));
    return min(2.0f * variance, SPECULAR_AA_THRESHOLD);
}

float normalMapRoughnessKernel(float averagedLength, float scale) {
    float r = min(averagedLength + NORMAL_MAP_LENGTH_NOISE, 1.0f);
    if (r >= 1.0f) return 0.0f;
    float kappa = (3.0f * r - r * r * r) / (1.0f - r * r);
    return 2.0f / kappa * scale * scale;
}

float specularAntialiasedRoughness(float perceptualRoughness, float kernel) {
    float alpha = perceptualRoughness * perceptualRoughness;
    return sqrt(sqrt(clamp(alpha * alpha + kernel, 0.0f, 1.0f)));
}

} // namespace nacre::shading
