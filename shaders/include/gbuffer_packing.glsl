// The G-buffer's words (gbuffer_layout.glsl): what the geometry pass packs into its integer targets and
// the lighting, AOV and volume passes unpack. Integer targets because llvmpipe fetches them without a
// format conversion: reading the surface, albedo and emission targets of the float and unorm layout
// cost 15-17 ms a full 1280x720 frame, one RGBA32UI texel with these unpacks 4.5 ms
// (docs/performance.md). Each quantity keeps the precision its float or unorm target had:
//   normal        octahedral (normal_encoding.glsl), two unorm16: packUnorm2x16(e * 0.5 + 0.5)
//   roughness, metallic   unorm16 each (1/65535 steps)
//   base color    sRGB-encoded unorm8 (the exact IEC 61966-2-1 curve: encoded against its decision
//                 thresholds, decoded by its table, both below), as the SRGB8_ALPHA8 target stored it;
//                 ambient occlusion linear unorm8 beside it
//   specular      dielectric F0 and specular weight, unorm16 each (the RGBA16 target's steps)
//   emission      three half floats in two words (the RGBA16F target's), clamped to the half maximum
// pack*/unpack* round-trip exactly what the targets held; GLSL rounds packUnorm* to the nearest code
// as a unorm target does. The CPU twin is engine/shading/GBufferPacking.cpp, same text.
#ifndef NACRE_GBUFFER_PACKING_GLSL
#define NACRE_GBUFFER_PACKING_GLSL

#include "include/normal_encoding.glsl"

// The sRGB decode by table: exact, and 3 ms a 1280x720 frame cheaper on llvmpipe than the curve's
// three pow (docs/performance.md).
const float SRGB8_TO_LINEAR[256] = float[](
#include "include/srgb8_to_linear.inc"
);
// The sRGB encode, exactly rounded and without pow (whose three calls cost the city's G-buffer pass
// 8 ms, docs/performance.md): a first guess within 0.4 codes of the curve (the linear segment exact,
// the power segment by Chilliant's three-root fit of x^(1/2.4), "sRGB approximations for HLSL", 2012),
// then the code whose interval between two decision thresholds (srgb8_thresholds.inc) holds x.
const float SRGB8_THRESHOLDS[256] = float[](
#include "include/srgb8_thresholds.inc"
);

uint packNormal(vec3 n) {
    return packUnorm2x16(octEncode(n) * 0.5f + 0.5f);
}

vec3 unpackNormal(uint word) {
    return octDecode(unpackUnorm2x16(word) * 2.0f - 1.0f);
}

uint srgb8Code(float linear) {
    float x = clamp(linear, 0.0f, 1.0f);
    float guess = x <= 0.0031308f ? 12.92f * x
                                  : 0.585122381f * sqrt(x) + 0.783140355f * sqrt(sqrt(x)) -
                                        0.368262736f * sqrt(sqrt(sqrt(x)));
    int code = clamp(int(guess * 255.0f + 0.5f), 0, 255);
    if (x >= SRGB8_THRESHOLDS[code])
        code += 1;
    else if (code > 0 && x < SRGB8_THRESHOLDS[code - 1])
        code -= 1;
    return uint(code);
}

uint packBaseColorOcclusion(vec3 baseColor, float occlusion) {
    return srgb8Code(baseColor.x) | (srgb8Code(baseColor.y) << 8u) | (srgb8Code(baseColor.z) << 16u) |
           (packUnorm4x8(vec4(0.0f, 0.0f, 0.0f, occlusion)) & 0xff000000u);
}

vec4 unpackBaseColorOcclusion(uint word) {
    return vec4(SRGB8_TO_LINEAR[word & 255u], SRGB8_TO_LINEAR[(word >> 8u) & 255u],
                SRGB8_TO_LINEAR[(word >> 16u) & 255u], float(word >> 24u) / 255.0f);
}

uvec2 packUnorm4x16(vec4 v) {
    return uvec2(packUnorm2x16(vec2(v.x, v.y)), packUnorm2x16(vec2(v.z, v.w)));
}

vec4 unpackUnorm4x16(uvec2 words) {
    vec2 low = unpackUnorm2x16(words.x);
    vec2 high = unpackUnorm2x16(words.y);
    return vec4(low.x, low.y, high.x, high.y);
}

// v is clamped to [0, MAX_EMISSION_GBUFFER] first: a half float above it would be infinite.
uvec2 packHalf3(vec3 v) {
    vec3 c = clamp(v, vec3(0.0f), vec3(MAX_EMISSION_GBUFFER));
    return uvec2(packHalf2x16(vec2(c.x, c.y)), packHalf2x16(vec2(c.z, 0.0f)));
}

vec3 unpackHalf3(uvec2 words) {
    vec2 low = unpackHalf2x16(words.x);
    return vec3(low.x, low.y, unpackHalf2x16(words.y).x);
}

#endif  // NACRE_GBUFFER_PACKING_GLSL
