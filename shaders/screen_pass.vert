// The lighting pass's full-screen triangle (fullscreen.vert's), and the pass's per-frame values handed
// to the fragment stage as inputs of that one triangle rather than read there as uniforms:
// llvmpipe (Mesa 22.3) loads a fragment shader's uniform lane by lane, with a bounds check each
// (vpextrd/vpinsrd sequences in its JIT code), while a triangle input costs one broadcast. The 16
// floats of the clip-to-world matrix alone cost 2.7 ms of the one-light frame at 1280x720
// (docs/lights.md). The fragment stage declares these inputs under SCREEN_PASS_INPUTS.
#include "include/constants.glsl"
#ifdef HAS_ENVIRONMENT
#include "include/sh.glsl"
#endif

uniform mat4 uClipToWorld;  // clip -> camera-relative world (inverted in double on the CPU)
uniform vec2 uPixelToNdc;   // 2 / the image's size in pixels
uniform vec3 uViewForward;  // camera's -Z in world space
uniform bool uOrthographic;
uniform float uExposureEv;
uniform int uTileCountX;    // tiled light culling's grid (TILED_CULLING)
uniform int uTileStride;

// gbuffer_position.glsl's: the same matrix product per pixel as with the uniforms, bit for bit.
// (Interpolating its part affine in the pixel's NDC instead was 0.3 ms cheaper but not exact enough:
// a light 1e-6 from a surface seen from 1 away was 10 % off, StabilityLightGLTest.)
flat out mat4 vClipToWorld;
flat out vec2 vPixelToNdc;
flat out vec3 vViewForward;
flat out int vOrthographic;
flat out float vExposureEv;
flat out ivec2 vTileGrid;  // uTileCountX, uTileStride
#ifdef HAS_ENVIRONMENT
uniform mat3 uEnvFromWorld;  // environment_light.glsl's
uniform float uEnvIntensity;
uniform float uEnvMaxLevel;
uniform float uBackgroundLevel;
flat out mat3 vEnvFromWorld;
flat out vec3 vEnvLevels;  // intensity, max level, background level
#ifdef SH_FLAT_INPUTS
flat out vec3 vShIrradiance[9];  // sh.glsl's coefficients up to order 2
#endif
#endif

void main() {
    // Vertices (-1,-1), (3,-1), (-1,3): one triangle covers the screen (no vertex buffer).
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(corner, 0.0, 1.0);
    vClipToWorld = uClipToWorld;
    vPixelToNdc = uPixelToNdc;
    vViewForward = uViewForward;
    vOrthographic = uOrthographic ? 1 : 0;
    vExposureEv = uExposureEv;
    vTileGrid = ivec2(uTileCountX, uTileStride);
#ifdef HAS_ENVIRONMENT
    vEnvFromWorld = uEnvFromWorld;
    vEnvLevels = vec3(uEnvIntensity, uEnvMaxLevel, uBackgroundLevel);
#ifdef SH_FLAT_INPUTS
    for (int i = 0; i < 9; ++i) vShIrradiance[i] = uShIrradiance[i].rgb;
#endif
#endif
}
