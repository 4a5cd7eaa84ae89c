// The range a G-buffer channel view spans (the viewer's position, depth and light-count views,
// apps/view/ChannelViewPass.h): per channel, the min and max of the covered pixels (alpha != 0) of an
// RGBA32F AOV image, NaN ignored, as view::channelToDisplay finds them on the CPU. One invocation per
// CHANNEL_RANGE_BLOCK x CHANNEL_RANGE_BLOCK pixel block, reduced in registers, then merged into the
// buffer with atomics on order-preserving keys of the floats; no shared memory and no barriers, which
// llvmpipe runs slowly (light_cull.comp says why).
#include "include/constants.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

const int CHANNEL_RANGE_BLOCK = 16;

layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uLinear;
// Cleared by the CPU to lo = 0xffffffff, hi = 0, covered = 0 before the dispatch.
layout(std430, binding = CHANNEL_RANGE_BINDING) buffer ChannelRange {
    uint rangeLo[3];
    uint rangeHi[3];
    uint rangeCovered;
};

// A uint key of a float that sorts as the float does (negative floats reversed, then the sign flipped).
uint orderedKey(float value) {
    uint bits = floatBitsToUint(value);
    return (bits & 0x80000000u) != 0u ? ~bits : bits | 0x80000000u;
}

void main() {
    ivec2 size = textureSize(uLinear, 0);
    ivec2 origin = ivec2(gl_GlobalInvocationID.xy) * CHANNEL_RANGE_BLOCK;
    if (origin.x >= size.x || origin.y >= size.y) return;
    uvec3 lo = uvec3(0xffffffffu), hi = uvec3(0u);
    uint covered = 0u;
    ivec2 end = min(origin + CHANNEL_RANGE_BLOCK, size);
    for (int y = origin.y; y < end.y; ++y) {
        for (int x = origin.x; x < end.x; ++x) {
            vec4 value = texelFetch(uLinear, ivec2(x, y), 0);
            if (value.a == 0.0) continue;
            ++covered;
            for (int c = 0; c < 3; ++c) {
                if (isnan(value[c])) continue;
                uint key = orderedKey(value[c]);
                lo[c] = min(lo[c], key);
                hi[c] = max(hi[c], key);
            }
        }
    }
    if (covered == 0u) return;
    atomicAdd(rangeCovered, covered);
    for (int c = 0; c < 3; ++c) {
        atomicMin(rangeLo[c], lo[c]);
        atomicMax(rangeHi[c], hi[c]);
    }
}
