#pragma once
// Punctual light attenuation: KHR_lights_punctual (glTF extension specification, "Range Property" and
// "Inner and Outer Cone Angles") and the course's parametric attenuation (slide "Attenuation Lumineuse
// Modulee"). GLSL twins: shaders/include/lights.glsl.

#include "shading/GlslTypes.h"

namespace nacre::shading {

// The range window of KHR_lights_punctual: clamp(1 - (d / range)^4, 0, 1); exactly 0 for d >= range,
// 1 at d = 0, continuous. range <= 0 means no range (infinite): 1.
float rangeWindow(float distance, float range);

// KHR_lights_punctual's physical falloff: rangeWindow(d, range) / d^2, with d clamped to at least
// MIN_LIGHT_DISTANCE in the 1 / d^2 (so the factor is at most 1e4). range <= 0: infinite range, 1 / d^2.
float inverseSquareAttenuation(float distance, float range);

// The course's attenuation 1 / (kc + kl d + kq d^2), k = (kc, kl, kq); the denominator is clamped to at
// least MIN_CLASSIC_ATTENUATION_DENOMINATOR. (0, 0, 1) is the inverse square law, (1, 0, 0) no falloff.
float classicAttenuation(float distance, vec3 k);

// KHR_lights_punctual's spot cone falloff, from the cosine cd of the angle between the spot's axis and
// the direction light -> point: t = clamp((cd - cosOuter) / (cosInner - cosOuter), 0, 1), returns t^2.
// 1 inside the inner cone, 0 outside the outer cone, monotonic between. cosInner - cosOuter is clamped
// to at least MIN_SPOT_COS_DIFFERENCE, so inner == outer gives a step over a 0.001 band of cosine.
// pointToLight and spotDirection need not be unit length; a zero one gives cd = 0.
float spotAttenuation(vec3 pointToLight, vec3 spotDirection, float cosOuter, float cosInner);

// A light's radius of influence (docs/lights.md): range when > 0; else where intensity * attenuation
// falls below cutoff lux (sqrt(I / cutoff), or the stable root of the classic quadratic).
float classicRadius(vec3 k, float threshold);
float lightRadius(float intensity, float range, bool classic, vec3 k, float cutoff);
// PI * cutoffRadiance * 2^-EV: the illuminance cut-off for a frame's exposure.
float lightCutoffIlluminance(float cutoffRadiance, float exposureEv);

} // namespace nacre::shading
