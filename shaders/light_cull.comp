// Tiled light culling (docs/lights.md): one work group per 16 x 16 pixel tile. The group takes the box
// of its covered pixels' camera-relative positions (the G-buffer's position target; tighter than the
// tile's frustum between its depth bounds, and it holds every shaded point), tests every light's
// sphere of influence (GpuLight.classic.w, lightRadius) against it (only the lights the CPU binned to
// the tile by their projected screen rectangle: the cost follows the lights' footprint), and writes the tile's list of the
// lights that reach it, in ascending order, so that the lighting pass adds them in the order of the
// unculled loop. Directional lights reach every tile.
#include "include/constants.glsl"
#include "include/brdf.glsl"
#include "include/lights.glsl"
#include "include/light_loop.glsl"

// One invocation per pixel column of the tile (16 x 1): each reduces its 16 pixels in registers before
// the shared atomics, which llvmpipe executes slowly (16 x 16 invocations with per-pixel atomics cost
// 82 ms at 1280 x 720; docs/lights.md).
layout(local_size_x = 16, local_size_y = 1) in;
const int GROUP_SIZE = 16;

layout(binding = 0) uniform sampler2D gPosition;
// Per tile, uTileStride uints: count, covered pixels, then up to uTileCapacity light indices.
layout(std430, binding = 1) writeonly buffer TileLights {
    uint tileLights[];
};
// Per tile: the number of lights that reach it (before the capacity clamp), covered pixels.
layout(std430, binding = 2) writeonly buffer TileStats {
    uint tileStats[];
};
// The CPU's binning (LightBins, binLightsToTiles): [0] the number of global candidates (tested in
// every tile), then their indices, then per tile the CSR offsets (from uOffsetsBase, tiles + 1 of
// them) into the tiles' candidate indices (from uIndicesBase).
layout(std430, binding = 3) readonly buffer LightBinsBuffer {
    uint lightBins[];
};
uniform int uGlobalCount;
uniform int uOffsetsBase;
uniform int uIndicesBase;
uniform int uTileCountX;
uniform int uTileStride;
uniform int uTileCapacity;

shared uint sBoundsMin[3];
shared uint sBoundsMax[3];
shared uint sCovered;
shared uint sMask[MAX_CULLED_LIGHTS / 32];

// Floats as uints whose unsigned order is the floats' order, for atomicMin / atomicMax.
uint orderedBits(float f) {
    uint u = floatBitsToUint(f);
    return (u & 0x80000000u) != 0u ? ~u : (u | 0x80000000u);
}
float fromOrderedBits(uint u) {
    return uintBitsToFloat((u & 0x80000000u) != 0u ? (u & 0x7FFFFFFFu) : ~u);
}

void main() {
    uint local = gl_LocalInvocationIndex;
    int words = (uLightCount + 31) / 32;
    if (local == 0u) {
        for (int c = 0; c < 3; ++c) {
            sBoundsMin[c] = 0xFFFFFFFFu;
            sBoundsMax[c] = 0u;
        }
        sCovered = 0u;
    }
    for (int w = int(local); w < words; w += GROUP_SIZE) sMask[w] = 0u;
    barrier();

    ivec2 size = textureSize(gPosition, 0);
    vec3 lo = vec3(3.4e38), hi = vec3(-3.4e38);
    uint covered = 0u;
    int x = int(gl_WorkGroupID.x) * LIGHT_TILE_SIZE + int(local);
    for (int row = 0; row < LIGHT_TILE_SIZE; ++row) {
        ivec2 pixel = ivec2(x, int(gl_WorkGroupID.y) * LIGHT_TILE_SIZE + row);
        if (!all(lessThan(pixel, size))) continue;
        vec4 position = texelFetch(gPosition, pixel, 0);
        if (position.w != 0.0) {
            lo = min(lo, position.xyz);
            hi = max(hi, position.xyz);
            ++covered;
        }
    }
    if (covered > 0u) {
        for (int c = 0; c < 3; ++c) {
            atomicMin(sBoundsMin[c], orderedBits(lo[c]));
            atomicMax(sBoundsMax[c], orderedBits(hi[c]));
        }
        atomicAdd(sCovered, covered);
    }
    barrier();

    if (sCovered > 0u) {
        lo = vec3(fromOrderedBits(sBoundsMin[0]), fromOrderedBits(sBoundsMin[1]), fromOrderedBits(sBoundsMin[2]));
        hi = vec3(fromOrderedBits(sBoundsMax[0]), fromOrderedBits(sBoundsMax[1]), fromOrderedBits(sBoundsMax[2]));
        // Only the candidates the CPU binned to this tile (the global ones, then the tile's own).
        int tile = int(gl_WorkGroupID.y) * uTileCountX + int(gl_WorkGroupID.x);
        int first = int(lightBins[uOffsetsBase + tile]);
        int tileCandidates = int(lightBins[uOffsetsBase + tile + 1]) - first;
        int candidates = uGlobalCount + tileCandidates;
        for (int k = int(local); k < candidates; k += GROUP_SIZE) {
            int i = k < uGlobalCount ? int(lightBins[1 + k]) : int(lightBins[uIndicesBase + first + k - uGlobalCount]);
            bool reaches = true;
            if (int(lights[i].directionType.w) != LIGHT_DIRECTIONAL) {
                vec3 center = lights[i].positionRange.xyz;
                vec3 outside = center - clamp(center, lo, hi);
                float radius = lights[i].classic.w;
                reaches = dot(outside, outside) <= radius * radius;
            }
            if (reaches) atomicOr(sMask[i >> 5], 1u << uint(i & 31));
        }
    }
    barrier();

    if (local == 0u) {
        int tile = int(gl_WorkGroupID.y) * uTileCountX + int(gl_WorkGroupID.x);
        int base = tile * uTileStride;
        int count = 0;
        uint total = 0u;
        if (sCovered > 0u) {
            for (int w = 0; w < words; ++w) {
                uint bits = sMask[w];
                total += uint(bitCount(bits));
                while (bits != 0u && count < uTileCapacity) {
                    tileLights[base + 2 + count] = uint(w * 32 + findLSB(bits));
                    bits &= bits - 1u;
                    ++count;
                }
            }
        }
        tileLights[base] = uint(count);
        tileLights[base + 1] = sCovered;
        tileStats[2 * tile] = total;
        tileStats[2 * tile + 1] = sCovered;
    }
}
