// A G-buffer pixel's camera-relative position, reconstructed from its depth (no position target:
// docs/pipeline.md; the full-screen passes take the depth from the surface word, the tile culling
// from the depth texture). Reversed Z with clip depth in [0, 1] (glClipControl GL_ZERO_TO_ONE): the
// window depth is the NDC z, and the cleared value 0 (the far plane, or infinity) marks the background.
// The float depth keeps a relative precision of 2^-24 of the distance at every distance (infinite far
// plane), as the RGBA32F position target it replaces did (docs/numerics.md).
#ifndef NACRE_GBUFFER_POSITION_GLSL
#define NACRE_GBUFFER_POSITION_GLSL

#include "include/clip_to_world.glsl"

#ifdef SCREEN_PASS_INPUTS
// The lighting pass gets the matrix and scale from screen_pass.vert (uniforms cost more there).
flat in mat4 vClipToWorld;
flat in vec2 vPixelToNdc;
#define POSITION_CLIP_TO_WORLD vClipToWorld
#define POSITION_PIXEL_TO_NDC vPixelToNdc
#else
uniform vec2 uPixelToNdc;  // 2 / the image's size in pixels
#define POSITION_CLIP_TO_WORLD uClipToWorld
#define POSITION_PIXEL_TO_NDC uPixelToNdc
#endif

// The camera-relative world position of a covered pixel (depth != 0) of the depth buffer.
vec3 positionAtDepth(ivec2 pixel, float depth) {
    vec2 ndc = (vec2(pixel) + 0.5) * POSITION_PIXEL_TO_NDC - 1.0;
    vec4 world = POSITION_CLIP_TO_WORLD * vec4(ndc, depth, 1.0);
    return world.xyz / world.w;
}

#endif  // NACRE_GBUFFER_POSITION_GLSL
