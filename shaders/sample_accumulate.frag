// One sample of a supersampled frame added to the sum (engine/render/SampleAccumulator.cpp; the
// blending is GL_ONE, GL_ONE). The source is read with texelFetch, so an SRGB8_ALPHA8 display target
// arrives decoded: display images are summed in display-linear values (after exposure and tone
// mapping, before the sRGB curve), radiance and AOVs as they are.
#include "include/constants.glsl"

layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uSample;

layout(location = 0) out vec4 outSum;

void main() {
    outSum = texelFetch(uSample, ivec2(gl_FragCoord.xy), 0);
}
