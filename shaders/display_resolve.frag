// Stenciled light volumes' last pass (engine/render/LightVolumes.cpp): the accumulated radiance through
// the display transform (display.glsl: exposure, tone mapping; the SRGB8_ALPHA8 target's store
// applies the sRGB curve), for PNG output.
#include "include/constants.glsl"
#include "include/display.glsl"

layout(binding = SOURCE_IMAGE_UNIT) uniform sampler2D uRadiance;

layout(location = 0) out vec4 outColor;

void main() {
    outColor = display(texelFetch(uRadiance, ivec2(gl_FragCoord.xy), 0).rgb);
}
