// Punctual light attenuation: KHR_lights_punctual ("Range Property", "Inner and Outer Cone Angles")
// and the course's parametric attenuation 1 / (kc + kl d + kq d^2) (slide "Attenuation Lumineuse
// Modulee"). The CPU twin is engine/shading/Lights.cpp, same text; docs/shading.md has the details.
//   rangeWindow: clamp(1 - (d / range)^4, 0, 1); range <= 0 means infinite (1).
//   inverseSquareAttenuation: rangeWindow / max(d, MIN_LIGHT_DISTANCE)^2.
//   classicAttenuation: 1 / max(kc + kl d + kq d^2, MIN_CLASSIC_ATTENUATION_DENOMINATOR).
//   spotAttenuation: t^2, t = clamp((cd - cosOuter) / max(cosInner - cosOuter, MIN_SPOT_COS_DIFFERENCE),
//     0, 1), cd = cosine between the spot axis and the light -> point direction.
#ifndef NACRE_LIGHTS_GLSL
#define NACRE_LIGHTS_GLSL

#ifndef NACRE_CONSTANTS_GLSL
#define NACRE_CONSTANTS_GLSL
#include "include/constants.glsl"
#endif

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

#endif  // NACRE_LIGHTS_GLSL
