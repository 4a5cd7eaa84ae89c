// The punctual lights of a frame and one light's contribution, shared by the deferred lighting pass
// (lighting.frag) and the forward path (gbuffer.frag with FORWARD), so that both evaluate the same code.
// Light-type variants: HAS_DIRECTIONAL, HAS_POINT, HAS_SPOT and HAS_CLASSIC (some light uses
// 1 / (kc + kl d + kq d^2)) compile only the branches for the light types the frame has;
// FIXED_LIGHT_COUNT = n compiles the light count in.
#ifndef NACRE_LIGHT_LOOP_GLSL
#define NACRE_LIGHT_LOOP_GLSL

// One punctual light, camera-relative (engine/render/LightData.h is the C++ side, std430).
struct GpuLight {
    vec4 positionRange;     // xyz: camera-relative position, w: range (<= 0: infinite)
    vec4 directionType;     // xyz: direction the light points to (unit), w: 0 directional, 1 point, 2 spot
    vec4 intensityModel;    // rgb: color * intensity (lux or candela), w: 0 inverse square, 1 classic
    vec4 spotCones;         // x: cos(outer), y: cos(inner)
    vec4 classic;           // xyz: kc, kl, kq of 1 / (kc + kl d + kq d^2); w: radius of influence
};
// The light buffer (std430, 5 vec4 per light) read as texels (constants.glsl says why), RGBA32UI ones
// whose bits are the floats: llvmpipe fetches an integer texel without a format conversion, which took
// the 4096-light lighting pass from 79-84 to 72-78 ms (docs/performance.md).
layout(binding = LIGHT_TEXELS_UNIT) uniform usamplerBuffer uLightTexels;

GpuLight lightAt(int index) {
    int texel = index * LIGHT_TEXELS_PER_LIGHT;
    GpuLight light;
    light.positionRange = uintBitsToFloat(texelFetch(uLightTexels, texel));
    light.directionType = uintBitsToFloat(texelFetch(uLightTexels, texel + 1));
    light.intensityModel = uintBitsToFloat(texelFetch(uLightTexels, texel + 2));
    light.spotCones = uintBitsToFloat(texelFetch(uLightTexels, texel + 3));
    light.classic = uintBitsToFloat(texelFetch(uLightTexels, texel + 4));
    return light;
}
uniform int uLightCount;
// The unculled loop's trip count: FIXED_LIGHT_COUNT when the variant has it (constants.glsl says why).
#ifdef FIXED_LIGHT_COUNT
#define LIGHT_LOOP_COUNT FIXED_LIGHT_COUNT
#else
#define LIGHT_LOOP_COUNT uLightCount
#endif

// The layers over the base material, each where the scene has it: HAS_COAT (the deferred passes'
// HAS_COAT_TARGET, the forward path's WRITE_COAT), KHR_materials_clearcoat's coat (clearcoat.glsl);
// HAS_SHEEN (HAS_SHEEN_TARGET, WRITE_SHEEN), KHR_materials_sheen's fibres (sheen.glsl). With either,
// HAS_LAYERS: the pixel's SurfaceLayers are passed to lightContribution's layered overload, which
// every light's response then goes through. Passed, not a global: Mesa warns of a global read in a
// function as used uninitialized.
#if defined(HAS_COAT_TARGET) || (defined(FORWARD) && defined(WRITE_COAT))
#define HAS_COAT
#include "include/clearcoat.glsl"
#endif
#if defined(HAS_SHEEN_TARGET) || (defined(FORWARD) && defined(WRITE_SHEEN))
#define HAS_SHEEN
#include "include/sheen.glsl"
#include "include/sheen_albedo.glsl"
#endif
#if defined(HAS_ANISOTROPY_TARGET) || (defined(FORWARD) && defined(WRITE_ANISOTROPY))
#define HAS_ANISOTROPY
#include "include/anisotropy.glsl"
#endif
#if defined(HAS_IRIDESCENCE_TARGET) || (defined(FORWARD) && defined(WRITE_IRIDESCENCE))
#define HAS_IRIDESCENCE
#include "include/iridescence.glsl"
#endif
#if defined(HAS_COAT) || defined(HAS_SHEEN) || defined(HAS_ANISOTROPY) || defined(HAS_IRIDESCENCE)
#define HAS_LAYERS
// The glTF layering, inside out (the Khronos Sample Viewer's "Layer blending"): the base (its specular
// lobe stretched with HAS_ANISOTROPY, anisotropy.glsl; its Fresnel ends a thin film's with
// HAS_IRIDESCENCE, iridescence.glsl, folded into the BrdfPoint itself by readLayers), under the sheen
// (sheen.glsl), under the coat (clearcoat.glsl). Each layer scales what is under it and adds its own lobe.
// Without anisotropy, sheen or coat the struct holds only a placeholder (GLSL has no empty struct).
struct SurfaceLayers {
#if !defined(HAS_ANISOTROPY) && !defined(HAS_SHEEN) && !defined(HAS_COAT)
    float unused;
#endif
#ifdef HAS_ANISOTROPY
    AnisotropyPoint anisotropy;
#endif
#ifdef HAS_SHEEN
    SheenPoint sheen;
#endif
#ifdef HAS_COAT
    CoatPoint coat;
#endif
};

// What the base keeps of its emission and environment light under the layers, towards the eye.
float layersBaseWeight(SurfaceLayers layers) {
    float weight = 1.0f;
#ifdef HAS_SHEEN
    weight *= layers.sheen.baseWeight;
#endif
#ifdef HAS_COAT
    weight *= layers.coat.baseWeight;
#endif
    return weight;
}
#endif

// The direction `l` to a light from a camera-relative position, and its attenuation there (range
// window, inverse square or the classic polynomial, spot cone).
float lightAttenuation(GpuLight light, vec3 n, vec3 position, out vec3 l) {
    int type = int(light.directionType.w);
    l = n;
    float attenuation = 1.0;
#ifdef HAS_DIRECTIONAL
    if (type == LIGHT_DIRECTIONAL) {
        l = -light.directionType.xyz;
    } else
#endif
    {
#if defined(HAS_POINT) || defined(HAS_SPOT)
        vec3 toLight = light.positionRange.xyz - position;
        float distance = length(toLight);
        // A light on the surface (distance 0) has no direction: any is as good, n keeps it lit.
        l = distance > 0.0 ? toLight * (1.0 / distance) : n;
#ifdef HAS_CLASSIC
        attenuation = light.intensityModel.w > 0.5 ? classicAttenuation(distance, light.classic.xyz)
                                                    : inverseSquareAttenuation(distance, light.positionRange.w);
        if (light.intensityModel.w > 0.5) attenuation *= rangeWindow(distance, light.positionRange.w);
#else
        attenuation = inverseSquareAttenuation(distance, light.positionRange.w);
#endif
#ifdef HAS_SPOT
        if (type == LIGHT_SPOT)
            attenuation *= spotAttenuation(toLight, light.directionType.xyz, light.spotCones.x, light.spotCones.y);
#endif
#endif
    }
    return attenuation;
}

// f(v, l) (n . l) E for one light at a camera-relative position (`point`: prepareBrdfPoint of the
// pixel's material, normal and view direction, computed once for all its lights).
vec3 lightContribution(GpuLight light, BrdfPoint point, vec3 position) {
    vec3 l;
    float attenuation = lightAttenuation(light, point.n, position, l);
    return brdfTimesCosineAt(point, l) * light.intensityModel.rgb * attenuation;
}

#ifdef HAS_LAYERS
// The same under the layers: the base's response (anisotropy.glsl's anisotropicBrdfTimesCosineAt with
// HAS_ANISOTROPY), sheen.glsl's sheenedBrdfTimesCosineAt (the base scaled by the sheen's
// min(1 - c E(N.V), 1 - c E(N.L)), plus its lobe), then clearcoat.glsl's coatedBrdfTimesCosineAt over
// that (scaled by 1 - clearcoat F_c(N_c.V), plus the coat's lobe).
vec3 lightContribution(GpuLight light, BrdfPoint point, SurfaceLayers layers, vec3 position) {
    vec3 l;
    float attenuation = lightAttenuation(light, point.n, position, l);
#ifdef HAS_ANISOTROPY
    vec3 response = anisotropicBrdfTimesCosineAt(point, layers.anisotropy, l);
#else
    vec3 response = brdfTimesCosineAt(point, l);
#endif
#ifdef HAS_SHEEN
    float albedoL = sheenAlbedo(clamp(dot(point.n, l), 0.0f, 1.0f), layers.sheen.roughness);
    response = response * sheenBaseWeightAt(layers.sheen, albedoL) + sheenTimesCosineAt(layers.sheen, point, l);
#endif
#ifdef HAS_COAT
    response = response * layers.coat.baseWeight + vec3(coatTimesCosineAt(layers.coat, l));
#endif
    return response * light.intensityModel.rgb * attenuation;
}
#endif

#endif  // NACRE_LIGHT_LOOP_GLSL
