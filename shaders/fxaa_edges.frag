// FXAA, step 1 (PostAaPass.cpp): the edge mask. Writes depth 1 where the pixel's cross passes FXAA's
// edge test and discards elsewhere (the mask is cleared to 0): the filter pass then tests depth, and
// llvmpipe shades only the 4x4 blocks that hold an edge pixel (it runs every branch of a shader for
// every lane, so an early return in fxaa.frag alone saves nothing).
#include "include/fxaa.glsl"

layout(binding = FXAA_LUMA_UNIT) uniform sampler2D uLuma;

void main() {
    // Two gathers hold the cross (and two corners): at the pixel's lower-left corner (left, center,
    // down, down-left) and at its upper-right corner (up, up-right, right, center). The sampler clamps
    // to the image's edge.
    const vec2 texelSize = 1.0 / vec2(textureSize(uLuma, 0));
    const vec4 lowerLeft = textureGather(uLuma, floor(gl_FragCoord.xy) * texelSize, 0);
    const vec4 upperRight = textureGather(uLuma, (floor(gl_FragCoord.xy) + 1.0) * texelSize, 0);
    const float center = lowerLeft.y, left = lowerLeft.x, down = lowerLeft.z;
    const float up = upperRight.x, right = upperRight.z;
    const float lumaMin = min(center, min(min(down, up), min(left, right)));
    const float lumaMax = max(center, max(max(down, up), max(left, right)));
    if (!fxaaIsEdge(lumaMax - lumaMin, lumaMax)) discard;
    gl_FragDepth = 1.0;
}
