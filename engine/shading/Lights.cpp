#include "shading/Lights.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/lights.glsl.

float rangeWindow(float distance, float range) {
    if (range <= 0.0f) return 1.0f;
    float ratio = distance / range;
    float ratio2 = ratio * ratio;
    return clamp(1.0f - ratio2 * ratio2, 0.0f, 1.0f);
}

float inverseSquareAttenuation(float distance, float range) {
    float d = max(distance, MIN_LIGHT_DISTANCE);
    return rangeWindow(distance, range) / (d * d);
}

float classicAttenuation(float distance, vec3 k) {
    float denominator = k.x + k.y * distance + k.z * distance * distance;
    return 1.0f / max(denominator, MIN_CLASSIC_ATTENUATION_DENOMINATOR);
}

float spotAttenuation(vec3 pointToLight, vec3 spotDirection, float cosOuter, float cosInner) {
    float lengths2 = dot(pointToLight, pointToLight) * dot(spotDirection, spotDirection);
    float cd = lengths2 > MIN_DIRECTION_LENGTH_SQUARED
                   ? dot(spotDirection, -pointToLight) * inversesqrt(lengths2)
                   : 0.0f;
    float scale = 1.0f / max(cosInner - cosOuter, MIN_SPOT_COS_DIFFERENCE);
    float t = clamp((cd - cosOuter) * scale, 0.0f, 1.0f);
    return t * t;
}

} // namespace nacre::shading
