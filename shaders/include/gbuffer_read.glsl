// Reading the G-buffer back at a pixel: its samplers and the material the BRDF needs, shared by the
// full-screen lighting pass (lighting.frag), the light volumes (light_volume.frag) and the AOV pass
// (aov.frag) so that all decode the same values. The layout is gbuffer_layout.glsl's, the words
// gbuffer_packing.glsl's. One RGBA32UI fetch gives a pixel's position (from the depth in w), normal
// and material; the specular and emission targets exist only where the scene needs them.
#ifndef NACRE_GBUFFER_READ_GLSL
#define NACRE_GBUFFER_READ_GLSL

#include "include/gbuffer_position.glsl"
#include "include/gbuffer_packing.glsl"
#ifdef HAS_COAT_TARGET
#include "include/clearcoat.glsl"
#endif

layout(binding = GBUFFER_SURFACE) uniform usampler2D gSurface;
#ifdef HAS_SPECULAR_TARGET
layout(binding = GBUFFER_SPECULAR) uniform usampler2D gSpecular;
#endif
#ifdef HAS_EMISSION_TARGET
layout(binding = GBUFFER_EMISSION) uniform usampler2D gEmission;
#endif
#ifdef HAS_COAT_TARGET
layout(binding = GBUFFER_COAT) uniform usampler2D gCoat;
#endif
#ifdef HAS_SHEEN_TARGET
layout(binding = GBUFFER_SHEEN) uniform usampler2D gSheen;
#endif
#ifdef HAS_ANISOTROPY_TARGET
layout(binding = GBUFFER_ANISOTROPY) uniform usampler2D gAnisotropy;
#endif
#ifdef HAS_IRIDESCENCE_TARGET
layout(binding = GBUFFER_IRIDESCENCE_UNIT) uniform usampler2D gIridescence;
#endif

// The camera-relative world position of a covered pixel. The surface target is not cleared: its words
// mean something only where a surface was drawn, the only pixels the passes that read it shade (their
// depth test, or the volumes' stencil, drops the others).
vec3 surfacePosition(ivec2 pixel, uvec4 surface) {
    return positionAtDepth(pixel, uintBitsToFloat(surface.w));
}

vec3 surfaceNormal(uvec4 surface) {
    return unpackNormal(surface.x);
}

// The material at a covered pixel, from its surface texel (and the specular target when the scene has
// one; otherwise glTF's default dielectric F0 and a specular weight of 1). occlusion: the ambient
// occlusion, which only the environment light uses.
MaterialInputs readMaterial(ivec2 pixel, uvec4 surface, out float occlusion) {
    vec2 roughnessMetallic = unpackUnorm2x16(surface.y);
    vec4 baseColorOcclusion = unpackBaseColorOcclusion(surface.z);
    occlusion = baseColorOcclusion.w;
    MaterialInputs material;
    material.baseColor = baseColorOcclusion.rgb;
    material.perceptualRoughness = roughnessMetallic.x;
    material.metallic = roughnessMetallic.y;
#ifdef HAS_SPECULAR_TARGET
    vec4 specular = unpackUnorm4x16(texelFetch(gSpecular, pixel, 0).xy);
    material.dielectricF0 = specular.rgb;
    material.specularWeight = specular.a;
#else
    material.dielectricF0 = vec3(DEFAULT_DIELECTRIC_F0);
    material.specularWeight = 1.0;
#endif
    return material;
}

#ifdef HAS_EMISSION_TARGET
vec3 readEmission(ivec2 pixel) {
    return unpackHalf3(texelFetch(gEmission, pixel, 0).xy);
}
#endif

#ifdef HAS_COAT_TARGET
// The coat at a covered pixel (KHR_materials_clearcoat; factor 0 where the material has none), ready
// for the light loop: clearcoat.glsl's prepareCoatPoint.
CoatPoint readCoat(ivec2 pixel, vec3 v) {
    uvec2 word = texelFetch(gCoat, pixel, 0).xy;
    vec2 factorRoughness = unpackUnorm2x16(word.y);
    return prepareCoatPoint(factorRoughness.x, factorRoughness.y, unpackNormal(word.x), v);
}
#endif

#ifdef HAS_SHEEN_TARGET
// The sheen color (rgb) and roughness (a) at a covered pixel (KHR_materials_sheen; color 0 where the
// material has none).
vec4 readSheen(ivec2 pixel) {
    return unpackBaseColorOcclusion(texelFetch(gSheen, pixel, 0).x);
}
#endif

#ifdef HAS_ANISOTROPY_TARGET
// The anisotropy direction (xyz, unit) and strength (w) at a covered pixel (KHR_materials_anisotropy;
// strength 0 where the material has none).
vec4 readAnisotropy(ivec2 pixel) {
    uvec2 word = texelFetch(gAnisotropy, pixel, 0).xy;
    return vec4(unpackNormal(word.x), unpackUnorm2x16(word.y).x);
}
#endif

#ifdef HAS_IRIDESCENCE_TARGET
// The film at a covered pixel (KHR_materials_iridescence): factor (0 where the material has none), film
// index, thickness in nm.
vec3 readIridescence(ivec2 pixel) {
    return unpackHalf3(texelFetch(gIridescence, pixel, 0).xy);
}
#endif

#ifdef HAS_LAYERS
// The layers at a covered pixel over its base point (light_loop.glsl's SurfaceLayers); baseRoughness:
// the base's perceptual roughness. With HAS_IRIDESCENCE the point's Fresnel ends become the film's
// (iridescence.glsl), before the layers that read the point are prepared.
SurfaceLayers readLayers(ivec2 pixel, inout BrdfPoint point, MaterialInputs material) {
    float baseRoughness = material.perceptualRoughness;
    SurfaceLayers layers;
#if !defined(HAS_ANISOTROPY) && !defined(HAS_SHEEN) && !defined(HAS_COAT)
    layers.unused = 0.0f;  // the film alone: the placeholder (light_loop.glsl)
#endif
#ifdef HAS_IRIDESCENCE
    vec3 film = readIridescence(pixel);
    point = iridescentBrdfPoint(point, material, film.x, film.y, film.z);
#endif
#ifdef HAS_ANISOTROPY
    vec4 anisotropy = readAnisotropy(pixel);
    layers.anisotropy = prepareAnisotropyPoint(anisotropy.xyz, anisotropy.w, baseRoughness, point);
#endif
#ifdef HAS_SHEEN
    vec4 sheen = readSheen(pixel);
    float roughness = clamp(sheen.a, MIN_SHEEN_ROUGHNESS, 1.0);
    layers.sheen = prepareSheenPoint(sheen.rgb, sheen.a, point, sheenAlbedo(point.NdotV, roughness));
#endif
#ifdef HAS_COAT
    layers.coat = readCoat(pixel, point.v);
#endif
    return layers;
}
#endif

#endif  // NACRE_GBUFFER_READ_GLSL
