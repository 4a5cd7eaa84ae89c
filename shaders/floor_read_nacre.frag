// nacre-bench's floor in Nacre's own layout: fetches the surface texel floor_write_nacre.frag wrote,
// unpacks its base color, roughness and depth as the lighting pass does (no BRDF), writes an 8-bit pixel.
#include "include/gbuffer_layout.glsl"
layout(binding = GBUFFER_SURFACE) uniform usampler2D gSurface;
layout(location = 0) out vec4 outColor;
void main() {
    uvec4 surface = texelFetch(gSurface, ivec2(gl_FragCoord.xy), 0);
    outColor = vec4(unpackUnorm4x8(surface.z).rgb * unpackUnorm2x16(surface.y).x + uintBitsToFloat(surface.w) * 1e-3, 1.0);
}
