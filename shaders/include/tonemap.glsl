// Exposure, tone mapping and the sRGB transfer functions: scene-referred linear Rec. 709 -> display.
// The CPU twins are engine/shading/Tonemap.cpp and ColorSpace.cpp, same text; docs/shading.md.
//   applyExposure: color * 2^ev.
//   tonemapPbrNeutral: Khronos PBR Neutral (KhronosGroup/ToneMapping, PBR_Neutral/pbrNeutral.glsl).
//   tonemapAces: the glTF Sample Viewer's toneMapACES_Hill (Hill's RRT + ODT fit, sRGB <-> AP1).
//   tonemapAcesExposureBoost: the Sample Viewer's exposure-boost variant, tonemapAces(color / 0.6).
//   linearToSrgb / srgbToLinear: the exact piecewise IEC 61966-2-1 curves, input clamped to [0, 1].
// Tone mappers clamp their input to [0, MAX_TONEMAP_INPUT], so Inf and huge values give [0, 1].
#ifndef NACRE_TONEMAP_GLSL
#define NACRE_TONEMAP_GLSL

#ifndef NACRE_CONSTANTS_GLSL
#define NACRE_CONSTANTS_GLSL
#include "include/constants.glsl"
#endif

vec3 applyExposure(vec3 color, float ev) {
    return color * exp2(ev);
}

vec3 tonemapPbrNeutral(vec3 color) {
    color = clamp(color, vec3(0.0f), vec3(MAX_TONEMAP_INPUT));
    float x = min(color.x, min(color.y, color.z));
    float offset = x < PBR_NEUTRAL_OFFSET_KNEE ? x - PBR_NEUTRAL_OFFSET_TAPER * x * x : PBR_NEUTRAL_OFFSET;
    color -= offset;

    float peak = max(color.x, max(color.y, color.z));
    if (peak < PBR_NEUTRAL_START_COMPRESSION) return color;

    float d = 1.0f - PBR_NEUTRAL_START_COMPRESSION;
    float newPeak = 1.0f - d * d / (peak + d - PBR_NEUTRAL_START_COMPRESSION);
    color *= newPeak / peak;

    float g = 1.0f - 1.0f / (PBR_NEUTRAL_DESATURATION * (peak - newPeak) + 1.0f);
    return mix(color, newPeak * vec3(1.0f), g);
}

vec3 acesRrtOdtFit(vec3 color) {
    vec3 a = color * (color + 0.0245786f) - 0.000090537f;
    vec3 b = color * (0.983729f * color + 0.4329510f) + 0.238081f;
    return a / b;
}

vec3 tonemapAces(vec3 color) {
    // sRGB => XYZ => D65_2_D60 => AP1 => RRT_SAT (column-major, as the Sample Viewer writes it).
    const mat3 ACES_INPUT_MATRIX =
        mat3(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f, 0.83777f);
    // ODT_SAT => XYZ => D60_2_D65 => sRGB.
    const mat3 ACES_OUTPUT_MATRIX =
        mat3(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f, -0.00605f, 1.07602f);
    color = clamp(color, vec3(0.0f), vec3(MAX_TONEMAP_INPUT));
    color = ACES_INPUT_MATRIX * color;
    color = acesRrtOdtFit(color);
    color = ACES_OUTPUT_MATRIX * color;
    return clamp(color, vec3(0.0f), vec3(1.0f));
}

vec3 tonemapAcesExposureBoost(vec3 color) {
    return tonemapAces(color / ACES_EXPOSURE_BOOST_DIVISOR);
}

float linearToSrgbChannel(float c) {
    c = clamp(c, 0.0f, 1.0f);
    return c <= SRGB_LINEAR_THRESHOLD ? SRGB_LINEAR_SLOPE * c
                                      : (1.0f + SRGB_OFFSET) * pow(c, 1.0f / SRGB_GAMMA) - SRGB_OFFSET;
}

vec3 linearToSrgb(vec3 color) {
    return vec3(linearToSrgbChannel(color.x), linearToSrgbChannel(color.y), linearToSrgbChannel(color.z));
}

float srgbToLinearChannel(float c) {
    c = clamp(c, 0.0f, 1.0f);
    return c <= SRGB_ENCODED_THRESHOLD ? c / SRGB_LINEAR_SLOPE
                                       : pow((c + SRGB_OFFSET) / (1.0f + SRGB_OFFSET), SRGB_GAMMA);
}

vec3 srgbToLinear(vec3 color) {
    return vec3(srgbToLinearChannel(color.x), srgbToLinearChannel(color.y), srgbToLinearChannel(color.z));
}

#endif  // NACRE_TONEMAP_GLSL
