// Stenciled light volumes, the lighting draw of one light (engine/render/LightVolumes.cpp): at each
// pixel the stencil pass marked as a surface inside the light's volume, read the G-buffer and add the
// light's f(v, l) (n . l) E to the radiance target (additive blending), with the same BRDF and light
// code as the tiled lighting pass (brdf.glsl, light_loop.glsl).
#include "include/constants.glsl"
#include "include/gbuffer_layout.glsl"
#include "include/brdf.glsl"
#include "include/lights.glsl"
#include "include/light_loop.glsl"
#include "include/gbuffer_read.glsl"

uniform int uLightIndex;
uniform bool uOrthographic;
uniform vec3 uViewForward;  // camera's -Z in world space (orthographic view direction)

layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    uvec4 surface = texelFetch(gSurface, pixel, 0);
    vec3 position = surfacePosition(pixel, surface);  // the stencil marks only covered pixels
    float occlusion;
    MaterialInputs material = readMaterial(pixel, surface, occlusion);
    vec3 n = surfaceNormal(surface);
    vec3 v = uOrthographic ? -uViewForward : normalize(-position);
#ifdef HAS_LAYERS
    BrdfPoint point = prepareBrdfPoint(material, n, v);
    SurfaceLayers layers = readLayers(pixel, point, material);
    vec3 radiance = lightContribution(lightAt(uLightIndex), point, layers, position);
#else
    vec3 radiance = lightContribution(lightAt(uLightIndex), prepareBrdfPoint(material, n, v), position);
#endif
    outColor = vec4(min(radiance, vec3(MAX_RADIANCE)), 0.0);  // alpha keeps the base pass's coverage
}
