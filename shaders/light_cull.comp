// Tiled light culling (docs/lights.md): one invocation per LIGHT_TILE_SIZE x LIGHT_TILE_SIZE pixel tile. It takes the box
// of the tile's covered pixels' camera-relative positions (reconstructed from the depth buffer; tighter than the
// tile's frustum between its depth bounds, and it holds every shaded point), tests every light's
// sphere of influence (uLightSpheres: GpuLight.classic.w, lightRadius) against it (only the lights the CPU binned to
// the tile by their projected screen rectangle: the cost follows the lights' footprint), and writes the tile's list of the
// lights that reach it, in ascending order, so that the lighting pass adds them in the order of the
// unculled loop. Directional lights reach every tile.
#include "include/constants.glsl"
#include "include/gbuffer_layout.glsl"
#include "include/gbuffer_position.glsl"

layout(binding = GBUFFER_DEPTH) uniform sampler2D gDepth;  // the G-buffer's depth texture

// One invocation per tile, LIGHT_CULL_TILES_PER_GROUP tiles of a row per work group: each invocation reduces its
// tile's positions in registers (its depths read four at a time with textureGather: 16 calls instead of
// 64 texel fetches, the pass 7.5 -> 4.5 ms with 4096 lights at 1280 x 720), then walks its candidates in ascending order and appends those that
// reach the box. No shared memory, atomics or barriers: llvmpipe runs a barrier by switching between
// invocations' coroutines, and the previous form (one invocation per pixel column, shared atomics for
// the box, a shared bit mask of MAX_CULLED_LIGHTS bits cleared and scanned per tile) spent most of its
// 11.7 ms there at 1280 x 720 with 4096 lights (docs/lights.md).
layout(local_size_x = LIGHT_CULL_TILES_PER_GROUP, local_size_y = 1) in;

// Per tile, uTileStride uints: count, covered pixels, 2 unused (TILE_LIST_HEADER_UINTS), then up to
// uTileCapacity light indices, padded to a whole group of 4 with uPaddingLight (the stride a multiple
// of 4: lighting.frag reads uvec4s and evaluates all 4).
layout(std430, binding = TILE_LISTS_BINDING) writeonly buffer TileLights {
    uint tileLights[];
};
// Per tile: the number of lights that reach it (before the capacity clamp), covered pixels.
layout(std430, binding = TILE_STATS_BINDING) writeonly buffer TileStats {
    uint tileStats[];
};
// The CPU's binning (LightBins, binLightsToTiles): [0] the number of global candidates (tested in
// every tile), then their indices, then per tile the CSR offsets (from uOffsetsBase, tiles + 1 of
// them) into the tiles' candidate indices (from uIndicesBase). Both lists are in ascending order.
layout(std430, binding = LIGHT_BINS_BINDING) readonly buffer LightBinsBuffer {
    uint lightBins[];
};
// Per light: camera-relative centre and radius of influence (GpuLight.classic.w), radius < 0 for a
// directional light. One texel per candidate instead of the three of the light's record it needs.
layout(binding = LIGHT_SPHERES_UNIT) uniform usamplerBuffer uLightSpheres;  // float bits, as light_loop.glsl
uniform int uGlobalCount;
uniform int uOffsetsBase;
uniform int uIndicesBase;
uniform int uTileCountX;
uniform int uTileStride;
uniform int uTileCapacity;
uniform int uPaddingLight;  // the index of render::paddingLight, which contributes exactly 0

const int NO_CANDIDATE = 0x7FFFFFFF;

void main() {
    ivec2 tileXY = ivec2(gl_GlobalInvocationID.xy);
    if (tileXY.x >= uTileCountX) return;
    ivec2 size = textureSize(gDepth, 0);
    ivec2 origin = tileXY * LIGHT_TILE_SIZE;
    ivec2 end = min(origin + LIGHT_TILE_SIZE, size);
    vec3 lo = vec3(3.4e38), hi = vec3(-3.4e38);
    uint covered = 0u;
    vec2 texelSize = 1.0 / vec2(size);
    const ivec2 GATHER_OFFSETS[4] = ivec2[4](ivec2(0, 1), ivec2(1, 1), ivec2(1, 0), ivec2(0, 0));
    for (int y = origin.y; y < end.y; y += 2)
        for (int x = origin.x; x < end.x; x += 2) {
            vec4 depths = textureGather(gDepth, vec2(x + 1, y + 1) * texelSize);
            for (int i = 0; i < 4; ++i) {
                ivec2 pixel = ivec2(x, y) + GATHER_OFFSETS[i];
                if (depths[i] != 0.0 && pixel.x < end.x && pixel.y < end.y) {
                    vec3 position = positionAtDepth(pixel, depths[i]);
                    lo = min(lo, position);
                    hi = max(hi, position);
                    ++covered;
                }
            }
        }

    int tile = tileXY.y * uTileCountX + tileXY.x;
    int base = tile * uTileStride;
    int count = 0;
    uint total = 0u;
    if (covered > 0u) {
        // Merge the global candidates with the tile's own: the list comes out in ascending order.
        int first = int(lightBins[uOffsetsBase + tile]);
        int tileCandidates = int(lightBins[uOffsetsBase + tile + 1]) - first;
        int g = 0, t = 0;
        while (g < uGlobalCount || t < tileCandidates) {
            int fromGlobal = g < uGlobalCount ? int(lightBins[1 + g]) : NO_CANDIDATE;
            int fromTile = t < tileCandidates ? int(lightBins[uIndicesBase + first + t]) : NO_CANDIDATE;
            int i = min(fromGlobal, fromTile);
            if (fromGlobal < fromTile) ++g;
            else ++t;
            vec4 sphere = uintBitsToFloat(texelFetch(uLightSpheres, i));
            vec3 outside = sphere.xyz - clamp(sphere.xyz, lo, hi);
            bool reaches = sphere.w < 0.0 || dot(outside, outside) <= sphere.w * sphere.w;
            if (reaches) {
                ++total;
                if (count < uTileCapacity) tileLights[base + TILE_LIST_HEADER_UINTS + count++] = uint(i);
            }
        }
    }
    // The list's last group of 4 filled with the padding light: lighting.frag evaluates whole groups
    // (the stride holds them). The count stays the lights that reach the tile.
    for (int padded = count; (padded & 3) != 0; ++padded)
        tileLights[base + TILE_LIST_HEADER_UINTS + padded] = uint(uPaddingLight);
    tileLights[base] = uint(count);
    tileLights[base + 1] = covered;
    tileStats[2 * tile] = total;
    tileStats[2 * tile + 1] = covered;
}
