// Arbitrary output variables: one G-buffer channel decoded to linear floats (world-space position
// and normal), background 0. Read back as a 32-bit float image (EXR).
#include "include/constants.glsl"
#include "include/gbuffer_layout.glsl"
#include "include/normal_encoding.glsl"
#include "include/gbuffer_position.glsl"

layout(binding = GBUFFER_SURFACE) uniform sampler2D gSurface;
layout(binding = GBUFFER_ALBEDO) uniform sampler2D gAlbedo;
#ifdef HAS_EMISSION_TARGET
layout(binding = GBUFFER_EMISSION) uniform sampler2D gEmission;
#endif
uniform int uChannel;       // AOV_* below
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

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 position = readPosition(pixel);
    if (position.w == 0.0) {
        outValue = vec4(0.0);
        return;
    }
    vec4 surface = texelFetch(gSurface, pixel, 0);
    vec3 value = vec3(0.0);
    if (uChannel == AOV_POSITION) value = position.xyz + uEyeWorld;
    else if (uChannel == AOV_NORMAL) value = octDecode(surface.xy * 2.0 - 1.0);
    else if (uChannel == AOV_ALBEDO) value = texelFetch(gAlbedo, pixel, 0).rgb;
    else if (uChannel == AOV_ROUGHNESS) value = vec3(surface.z);
    else if (uChannel == AOV_METALLIC) value = vec3(surface.w);
    else if (uChannel == AOV_DEPTH) value = vec3(dot(position.xyz, uViewForward));  // view-space depth
#ifdef HAS_EMISSION_TARGET
    else if (uChannel == AOV_EMISSIVE) value = texelFetch(gEmission, pixel, 0).rgb;
#endif
    outValue = vec4(value, 1.0);
}
