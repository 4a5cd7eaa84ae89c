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
#include "include/brdf.glsl"
#include "include/lights.glsl"
#include "include/light_loop.glsl"
#include "include/display.glsl"
#include "include/gbuffer_read.glsl"
#ifdef HAS_ENVIRONMENT
#include "include/environment_light.glsl"
#endif

#ifdef TILED_CULLING
// The tile's light list (light_cull.comp): per LIGHT_TILE_SIZE x LIGHT_TILE_SIZE tile, vTileGrid.y uints:
// a header (count, covered pixels, 2 unused), then the indices of the lights whose sphere of influence
// meets the tile's box, in ascending order, read 4 at a time as RGBA32UI texels (constants.glsl's
// TILE_LIST_HEADER_UINTS says why).
layout(binding = TILE_LISTS_UNIT) uniform usamplerBuffer uTileLists;
flat in ivec2 vTileGrid;  // tiles in a row, uints per tile list
#endif
flat in int vOrthographic;
flat in vec3 vViewForward;  // camera's -Z in world space (orthographic view direction)

layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    // Only covered pixels run this shader: the pass's depth test drops the background (LightingPass.cpp),
    // which the pass cleared or the background pass draws.
    uvec4 surface = texelFetch(gSurface, pixel, 0);
    vec3 position = surfacePosition(pixel, surface);
    float occlusion;
    MaterialInputs material = readMaterial(pixel, surface, occlusion);
    vec3 n = surfaceNormal(surface);
    // The eye is at the origin of camera-relative space; an orthographic view looks along one axis.
    vec3 v = vOrthographic != 0 ? -vViewForward : normalize(-position);

    BrdfPoint point = prepareBrdfPoint(material, n, v);
#ifdef HAS_LAYERS
    SurfaceLayers layers = readLayers(pixel, point, material);
#endif
    vec3 radiance = vec3(0.0);
    int evaluated = 0;
#ifdef HAS_EMISSION_TARGET
#ifdef HAS_LAYERS
    radiance += readEmission(pixel) * layersBaseWeight(layers);  // under the coat and the sheen
#else
    radiance += readEmission(pixel);
#endif
#endif
#ifdef TILED_CULLING
    // Only the lights that reach this pixel's tile, in the order of the unculled loop. Every listed
    // light is evaluated: testing each one's sphere against the pixel first made the 4096-light frame's
    // pass slower on llvmpipe (82 against 72 ms), which evaluates both sides of a branch unless all the
    // lanes of a SIMD block agree; a light whose sphere misses the pixel adds 0 (range window) or less
    // than the cut-off (docs/lights.md).
    // In texels of 4 uints: the header, then the groups of 4 indices.
    int tileBase = ((pixel.y / LIGHT_TILE_SIZE) * vTileGrid.x + pixel.x / LIGHT_TILE_SIZE) * (vTileGrid.y / 4);
    int tileCount = int(texelFetch(uTileLists, tileBase).x);
    // Whole groups of 4: the last one is padded with a light that adds exactly 0 (render::paddingLight),
    // which costs less than a remainder test's per-lane loop mask (docs/performance.md).
    for (int k = 0; k < tileCount; k += 4) {
        uvec4 indices = texelFetch(uTileLists, tileBase + TILE_LIST_HEADER_UINTS / 4 + k / 4);
#ifdef HAS_LAYERS
        for (int j = 0; j < 4; ++j) radiance += lightContribution(lightAt(int(indices[j])), point, layers, position);
#else
        for (int j = 0; j < 4; ++j) radiance += lightContribution(lightAt(int(indices[j])), point, position);
#endif
    }
    evaluated = tileCount;
#else
    for (int i = 0; i < LIGHT_LOOP_COUNT; ++i)
#ifdef HAS_LAYERS
        radiance += lightContribution(lightAt(i), point, layers, position);
#else
        radiance += lightContribution(lightAt(i), point, position);
#endif
    evaluated = uLightCount;
#endif
#ifdef LIGHT_COUNT
    outColor = vec4(vec3(float(evaluated)), 1.0);
    return;
#endif
#ifdef HAS_ENVIRONMENT
#ifdef HAS_LAYERS
    radiance += layeredEnvironmentLight(material, point, occlusion, layers);
#else
    radiance += environmentLight(material, n, v, occlusion);
#endif
#endif
    outColor = display(radiance);
#ifdef KEEP_RADIANCE
    outRadiance = linearRadiance(radiance);
#endif
}
