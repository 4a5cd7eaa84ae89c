// Reading the G-buffer back at a pixel: its samplers and the material the BRDF needs, shared by the
// full-screen lighting pass (lighting.frag) and the light volumes (light_volume.frag) so that both
// decode the same values. The layout is gbuffer_layout.glsl's.
#ifndef NACRE_GBUFFER_READ_GLSL
#define NACRE_GBUFFER_READ_GLSL

#include "include/gbuffer_position.glsl"

layout(binding = GBUFFER_SURFACE) uniform sampler2D gSurface;
layout(binding = GBUFFER_ALBEDO) uniform sampler2D gAlbedo;
#ifdef HAS_SPECULAR_TARGET
layout(binding = GBUFFER_SPECULAR) uniform sampler2D gSpecular;
#endif

// The material at a covered pixel, from its surface and albedo texels (and the specular target when the
// scene has one; otherwise glTF's default dielectric F0 and a specular weight of 1).
MaterialInputs readMaterial(ivec2 pixel, vec4 surface, vec4 albedo) {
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
    return material;
}

#endif  // NACRE_GBUFFER_READ_GLSL
