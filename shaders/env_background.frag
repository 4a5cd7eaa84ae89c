// The forward path's background (engine/render/ForwardPass.cpp): where no surface was drawn (the depth
// test passes only where the depth buffer still holds its clear value), the environment seen through
// the pixel, as the deferred lighting pass shows it (environment_light.glsl).
#ifndef ENV_BACKGROUND
#define ENV_BACKGROUND  // this pass is the background
#endif
#include "include/constants.glsl"
#include "include/brdf.glsl"
#include "include/display.glsl"
#include "include/environment_light.glsl"

uniform bool uOrthographic;
uniform vec3 uViewForward;  // camera's -Z in world space (orthographic view direction)
uniform vec2 uImageSize;

layout(location = 0) out vec4 outColor;

void main() {
    vec3 background = environmentBackground(ivec2(gl_FragCoord.xy), uImageSize, uOrthographic, uViewForward);
    outColor = display(background);
#ifdef KEEP_RADIANCE
    outRadiance = linearRadiance(background);
#endif
}
