// FXAA, step 0 (PostAaPass.cpp): the display image's luma, stored in 16 bits (GL_R16; FXAA 3.11 keeps
// 8 in alpha), which the edge test and the search read: a bilinear read of it costs llvmpipe a
// fraction of an sRGB RGBA8 read and its square root, and is filtered in float (an 8-bit texture
// would be filtered with 8-bit weights).
#include "include/fxaa.glsl"

layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uDisplay;

layout(location = 0) out float outLuma;

void main() {
    outLuma = fxaaLuma(texelFetch(uDisplay, ivec2(gl_FragCoord.xy), 0).rgb);
}
