// Arbitrary output variables: one G-buffer channel decoded to linear floats (world-space position
// and normal), background 0. Read back as a 32-bit float image (EXR).
#include "include/constants.glsl"
#include "include/gbuffer_layout.glsl"
#include "include/brdf.glsl"
#include "include/gbuffer_read.glsl"
// The channel, a compile-time constant (AovPass.cpp defines AOV_CHANNEL, render::Aov): each AOV's
// program decodes only what its channel reads (the depth's reads the surface word's depth bits alone).
#ifndef AOV_CHANNEL
#define AOV_CHANNEL 0
#endif
const int CHANNEL = AOV_CHANNEL;
uniform vec3 uEyeWorld;     // camera position (float; the CPU adds it in double for far scenes)
uniform vec3 uViewForward;

layout(location = 0) out vec4 outValue;

const int AOV_POSITION = 0;
const int AOV_NORMAL = 1;
const int AOV_ALBEDO = 2;
const int AOV_ROUGHNESS = 3;
const int AOV_METALLIC = 4;
const int AOV_DEPTH = 5;
const int AOV_EMISSIVE = 6;
const int AOV_CLEARCOAT = 8;         // (factor, roughness, 0)
const int AOV_CLEARCOAT_NORMAL = 9;
const int AOV_SHEEN = 10;            // the sheen color
const int AOV_SHEEN_ROUGHNESS = 11;
const int AOV_ANISOTROPY = 12;            // (strength, 0, 0)
const int AOV_ANISOTROPY_DIRECTION = 13;
const int AOV_IRIDESCENCE = 14;           // (factor, film index, thickness nm)
const int AOV_NODE = 15;                  // the glTF node index
const int AOV_MATERIAL = 16;              // the glTF material index (-1: the default material)

#ifdef HAS_IDS_TARGET
layout(binding = GBUFFER_IDS) uniform usampler2D gIds;
#endif

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    uvec4 surface = texelFetch(gSurface, pixel, 0);
    vec3 position = surfacePosition(pixel, surface);  // a covered pixel: AovPass.cpp tests the depth
    float occlusion;
    MaterialInputs material = readMaterial(pixel, surface, occlusion);
    vec3 value = vec3(0.0);
    if (CHANNEL == AOV_POSITION) value = position + uEyeWorld;
    else if (CHANNEL == AOV_NORMAL) value = surfaceNormal(surface);
    else if (CHANNEL == AOV_ALBEDO) value = material.baseColor;
    else if (CHANNEL == AOV_ROUGHNESS) value = vec3(material.perceptualRoughness);
    else if (CHANNEL == AOV_METALLIC) value = vec3(material.metallic);
    else if (CHANNEL == AOV_DEPTH) value = vec3(dot(position, uViewForward));  // view-space depth
#ifdef HAS_EMISSION_TARGET
    else if (CHANNEL == AOV_EMISSIVE) value = readEmission(pixel);
#endif
#ifdef HAS_COAT_TARGET
    else if (CHANNEL == AOV_CLEARCOAT) value = vec3(unpackUnorm2x16(texelFetch(gCoat, pixel, 0).y), 0.0);
    else if (CHANNEL == AOV_CLEARCOAT_NORMAL) value = unpackNormal(texelFetch(gCoat, pixel, 0).x);
#else
    else if (CHANNEL == AOV_CLEARCOAT_NORMAL) value = surfaceNormal(surface);  // no coat: the surface's
#endif
#ifdef HAS_SHEEN_TARGET
    if (CHANNEL == AOV_SHEEN) value = readSheen(pixel).rgb;
    else if (CHANNEL == AOV_SHEEN_ROUGHNESS) value = vec3(readSheen(pixel).a);
#endif
#ifdef HAS_ANISOTROPY_TARGET
    if (CHANNEL == AOV_ANISOTROPY) value = vec3(readAnisotropy(pixel).w, 0.0, 0.0);
    else if (CHANNEL == AOV_ANISOTROPY_DIRECTION) value = readAnisotropy(pixel).xyz;
#endif
#ifdef HAS_IRIDESCENCE_TARGET
    if (CHANNEL == AOV_IRIDESCENCE) value = readIridescence(pixel);
#endif
#ifdef HAS_IDS_TARGET
    // The words hold the indices' two's complement bits (the default material's -1): int() keeps the
    // bits, and a float holds every index below 2^24 exactly.
    uvec2 ids = texelFetch(gIds, pixel, 0).xy;
    if (CHANNEL == AOV_NODE) value = vec3(float(int(ids.x)));
    else if (CHANNEL == AOV_MATERIAL) value = vec3(float(int(ids.y)));
#endif
    outValue = vec4(value, 1.0);
}
