// Lighting pass: for each covered pixel, read the G-buffer once and sum every punctual light's
// contribution L_o = sum_i f(v, l_i) (n . l_i) E_i (the rendering equation for point sources, the
// course's slide "Equation du rendu"; BRDF of glTF 2.0 Appendix B in brdf.glsl). Emission is already
// in the target (written by the G-buffer pass); this pass adds to it by blending when it is there.
#include "include/constants.glsl"
#include "include/gbuffer_layout.glsl"
#include "include/normal_encoding.glsl"
#include "include/brdf.glsl"
#include "include/lights.glsl"

layout(binding = GBUFFER_POSITION) uniform sampler2D gPosition;
layout(binding = GBUFFER_SURFACE) uniform sampler2D gSurface;
layout(binding = GBUFFER_ALBEDO) uniform sampler2D gAlbedo;
#ifdef HAS_SPECULAR_TARGET
layout(binding = GBUFFER_SPECULAR) uniform sampler2D gSpecular;
#endif

// One punctual light, camera-relative (engine/render/LightData.h is the C++ side, std430).
struct GpuLight {
    vec4 positionRange;     // xyz: camera-relative position, w: range (<= 0: infinite)
    vec4 directionType;     // xyz: direction the light points to (unit), w: 0 directional, 1 point, 2 spot
    vec4 intensityModel;    // rgb: color * intensity (lux or candela), w: 0 inverse square, 1 classic
    vec4 spotCones;         // x: cos(outer), y: cos(inner)
    vec4 classic;           // xyz: kc, kl, kq of 1 / (kc + kl d + kq d^2)
};
layout(std430, binding = 0) readonly buffer Lights {
    GpuLight lights[];
};
uniform int uLightCount;
uniform bool uOrthographic;
uniform vec3 uViewForward;  // camera's -Z in world space (orthographic view direction)

layout(location = 0) out vec4 outRadiance;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 position = texelFetch(gPosition, pixel, 0);
    if (position.w == 0.0) discard;  // background: nothing was drawn here
    vec4 surface = texelFetch(gSurface, pixel, 0);
    vec4 albedo = texelFetch(gAlbedo, pixel, 0);

    MaterialInputs material;
    material.baseColor = albedo.rgb;
    material.perceptualRoughness = surface.z;
    material.metallic = surface.w;
#ifdef HAS_SPECULAR_TARGET
    vec4 specular = texelFetch(gSpecular, pixel, 0);
    material.dielectricF0 = specular.rgb;
    material.specularWeight = specular.a;
#else
    material.dielectricF0 = vec3(DEFAULT_DIELECTRIC_F0);
    material.specularWeight = 1.0;
#endif

    vec3 n = octDecode(surface.xy * 2.0 - 1.0);
    // The eye is at the origin of camera-relative space; an orthographic view looks along one axis.
    vec3 v = uOrthographic ? -uViewForward : normalize(-position.xyz);

    vec3 radiance = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        GpuLight light = lights[i];
        int type = int(light.directionType.w);
        vec3 l;
        float attenuation = 1.0;
        if (type == LIGHT_DIRECTIONAL) {
            l = -light.directionType.xyz;
        } else {
            vec3 toLight = light.positionRange.xyz - position.xyz;
            float distance = length(toLight);
            // A light on the surface (distance 0) has no direction: any is as good, n keeps it lit.
            l = distance > 0.0 ? toLight / distance : n;
            attenuation = light.intensityModel.w > 0.5 ? classicAttenuation(distance, light.classic.xyz)
                                                        : inverseSquareAttenuation(distance, light.positionRange.w);
            if (light.intensityModel.w > 0.5) attenuation *= rangeWindow(distance, light.positionRange.w);
            if (type == LIGHT_SPOT)
                attenuation *= spotAttenuation(toLight, light.directionType.xyz, light.spotCones.x, light.spotCones.y);
        }
        radiance += brdfTimesCosine(material, n, v, l) * light.intensityModel.rgb * attenuation;
    }
    outRadiance = vec4(min(radiance, vec3(MAX_RADIANCE)), 1.0);
}
