// The mean of a supersampled display image's frames (engine/render/SampleAccumulator.cpp): the sum
// times 1/N, opaque as every display frame is (a sum the lighting pass made holds the coverage in its
// alpha), stored through the sRGB curve by the SRGB8_ALPHA8 target.
#include "include/constants.glsl"

layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uSum;
uniform float uInverseSampleCount;

layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(texelFetch(uSum, ivec2(gl_FragCoord.xy), 0).rgb * uInverseSampleCount, 1.0);
}
