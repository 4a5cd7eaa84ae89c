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

// The radius of influence of a light whose attenuation is 1 / (kc + kl d + kq d^2): the larger root of
// kq d^2 + kl d + (kc - threshold) = 0, threshold = intensity / cutoff. The coefficients are scaled by
// the largest magnitude first (no overflow in b^2 or 4ac), and each sign of b uses the root formula
// that adds two positive numbers (no cancellation): -2c / (b + sqrt(b^2 - 4ac)) for b >= 0, which is
// also -c / b when kq = 0; (sqrt(b^2 - 4ac) - b) / 2a for b < 0. kc >= threshold: 0 (never above the
// cut-off); kl = kq = 0 or kq < 0: MAX_LIGHT_RADIUS (the denominator never exceeds the threshold).
float classicRadius(vec3 k, float threshold) {
    float c = k.x - threshold;
    if (c >= 0.0f) return 0.0f;
    if (k.z < 0.0f) return MAX_LIGHT_RADIUS;
    float s = max(max(k.z, abs(k.y)), -c);
    float a = k.z / s;
    float b = k.y / s;
    c = c / s;
    float root = sqrt(b * b - 4.0f * a * c);
    float d = b >= 0.0f ? -2.0f * c / (b + root) : (root - b) / (2.0f * a);
    return d >= 0.0f ? min(d, MAX_LIGHT_RADIUS) : MAX_LIGHT_RADIUS;
}

// A punctual light's radius of influence: its range when it has one (exact: the range window is 0
// beyond it); else the distance beyond which intensity * attenuation < cutoff (lux): sqrt(I / cutoff)
// for the inverse square law, classicRadius for 1 / (kc + kl d + kq d^2). intensity is the largest
// channel of color * intensity; cutoff <= 0 means no cut-off (an effectively infinite radius).
float lightRadius(float intensity, float range, bool classic, vec3 k, float cutoff) {
    if (range > 0.0f) return range;
    if (!(intensity > 0.0f)) return 0.0f;
    float threshold = cutoff > 0.0f ? min(intensity / cutoff, MAX_LIGHT_THRESHOLD) : MAX_LIGHT_THRESHOLD;
    if (!classic) return sqrt(threshold);
    return classicRadius(k, threshold);
}

// The illuminance cut-off of lightRadius for a frame at exposure EV: a light dropped beyond its radius
// adds at most cutoffRadiance * 2^-EV of radiance to a white Lambertian surface (pi * L = E).
float lightCutoffIlluminance(float cutoffRadiance, float exposureEv) {
    return PI * cutoffRadiance * exp2(-exposureEv);
}

#endif  // NACRE_LIGHTS_GLSL
