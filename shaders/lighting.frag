// Lighting pass: for each covered pixel, read the G-buffer once and sum the emission and every
// punctual light's contribution, L_o = L_e + sum_i f(v, l_i) (n . l_i) E_i (the rendering equation for
// point sources, the course's slide "Equation du rendu"; BRDF of glTF 2.0 Appendix B in brdf.glsl).
// OUTPUT_DISPLAY: the display transform (exposure, tone mapping, sRGB) is applied here, in the same
// pass, and an 8-bit image is written; otherwise linear radiance goes to a 32-bit float target (EXR).
// KEEP_RADIANCE: the display image and, beside it, the linear radiance (display.glsl).
// LIGHT_COUNT (--aov light-count): instead of radiance, the number of lights evaluated at the pixel.
// The vertex stage is screen_pass.vert, which hands over the per-frame values as inputs.
#define SCREEN_PASS_INPUTS
#include "include/constants.glsl"
#include "include/gbuffer_layout.glsl"
#include "include/normal_encoding.glsl"
#include "include/brdf.glsl"
#include "include/lights.glsl"
#include "include/light_loop.glsl"
#include "include/display.glsl"
#include "include/gbuffer_read.glsl"
#ifdef HAS_ENVIRONMENT
#include "include/environment_light.glsl"
#endif

#ifdef HAS_EMISSION_TARGET
layout(binding = GBUFFER_EMISSION) uniform sampler2D gEmission;
#endif

#ifdef TILED_CULLING
// The tile's light list (light_cull.comp): per LIGHT_TILE_SIZE x LIGHT_TILE_SIZE tile, vTileGrid.y uints: count, covered pixels,
// then the indices of the lights whose sphere of influence meets the tile's box, in ascending order.
layout(std430, binding = TILE_LISTS_BINDING) readonly buffer TileLights {
    uint tileLights[];
};
flat in ivec2 vTileGrid;  // tiles in a row, uints per tile list
#endif
flat in int vOrthographic;
flat in vec3 vViewForward;  // camera's -Z in world space (orthographic view direction)

layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 position = readPosition(pixel);
    if (position.w == 0.0) {  // background: nothing was drawn here (written, so no clear is needed)
#ifdef ENV_BACKGROUND
        vec3 background = environmentBackground(pixel, vec2(textureSize(gDepth, 0)), vOrthographic != 0, vViewForward);
        outColor = display(background);
#ifdef KEEP_RADIANCE
        outRadiance = linearRadiance(background);
#endif
        return;
#endif
#ifdef OUTPUT_DISPLAY
        outColor = vec4(0.0, 0.0, 0.0, 1.0);
#else
        outColor = vec4(0.0);
#endif
#ifdef KEEP_RADIANCE
        outRadiance = vec4(0.0);
#endif
        return;
    }
    vec4 surface = texelFetch(gSurface, pixel, 0);
    vec4 albedo = texelFetch(gAlbedo, pixel, 0);

    MaterialInputs material = readMaterial(pixel, surface, albedo);

    vec3 n = octDecode(surface.xy * 2.0 - 1.0);
    // The eye is at the origin of camera-relative space; an orthographic view looks along one axis.
    vec3 v = vOrthographic != 0 ? -vViewForward : normalize(-position.xyz);

    BrdfPoint point = prepareBrdfPoint(material, n, v);
    vec3 radiance = vec3(0.0);
    int evaluated = 0;
#ifdef HAS_EMISSION_TARGET
    radiance += texelFetch(gEmission, pixel, 0).rgb;
#endif
#ifdef TILED_CULLING
    // Only the lights that reach this pixel's tile, in the order of the unculled loop. Every listed
    // light is evaluated: testing each one's sphere against the pixel first made the 4096-light frame's
    // pass slower on llvmpipe (82 against 72 ms), which evaluates both sides of a branch unless all the
    // lanes of a SIMD block agree; a light whose sphere misses the pixel adds 0 (range window) or less
    // than the cut-off (docs/lights.md).
    int tileBase = ((pixel.y / LIGHT_TILE_SIZE) * vTileGrid.x + pixel.x / LIGHT_TILE_SIZE) * vTileGrid.y;
    int tileCount = int(tileLights[tileBase]);
    for (int k = 0; k < tileCount; ++k)
        radiance += lightContribution(lightAt(int(tileLights[tileBase + 2 + k])), point, position.xyz);
    evaluated = tileCount;
#else
    for (int i = 0; i < LIGHT_LOOP_COUNT; ++i)
        radiance += lightContribution(lightAt(i), point, position.xyz);
    evaluated = uLightCount;
#endif
#ifdef LIGHT_COUNT
    outColor = vec4(vec3(float(evaluated)), 1.0);
    return;
#endif
#ifdef HAS_ENVIRONMENT
    radiance += environmentLight(material, n, v, albedo.a);  // albedo.a: ambient occlusion
#endif
    outColor = display(radiance);
#ifdef KEEP_RADIANCE
    outRadiance = linearRadiance(radiance);
#endif
}
