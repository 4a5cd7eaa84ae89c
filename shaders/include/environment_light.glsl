// The environment light (docs/environment.md), shared by the deferred lighting pass (lighting.frag),
// the forward path (forward_shading.glsl) and its background pass (env_background.frag): SH irradiance
// (sh.glsl's uniform block), the GGX-prefiltered cube (one roughness per level; ENV_SPECULAR_SH: the SH
// radiance instead) and the DFG table. ENV_BACKGROUND: what shows where no surface was drawn.
#ifndef NACRE_ENVIRONMENT_LIGHT_GLSL
#define NACRE_ENVIRONMENT_LIGHT_GLSL

#include "include/sh.glsl"
#include "include/ibl.glsl"
#include "include/clip_to_world.glsl"

#ifndef ENV_SPECULAR_SH
layout(binding = ENV_SPECULAR_UNIT) uniform samplerCube uEnvSpecular;
#endif
layout(binding = ENV_DFG_UNIT) uniform sampler2D uDfg;
#ifdef SCREEN_PASS_INPUTS
// The lighting pass: screen_pass.vert hands these over (a uniform costs lane by lane there).
flat in mat3 vEnvFromWorld;
flat in vec3 vEnvLevels;  // intensity, max level, background level
#define ENV_FROM_WORLD vEnvFromWorld
#define ENV_INTENSITY vEnvLevels.x
#define ENV_MAX_LEVEL vEnvLevels.y
#define ENV_BACKGROUND_LEVEL vEnvLevels.z
#define ENV_CLIP_TO_WORLD vClipToWorld  // gbuffer_position.glsl's flat input
#else
uniform mat3 uEnvFromWorld;     // inverse of the environment's rotation about +Y
uniform float uEnvIntensity;
uniform float uEnvMaxLevel;     // the prefiltered cube's last level, where roughness = 1
#ifdef ENV_BACKGROUND
uniform float uBackgroundLevel;       // cube level shown behind the scene (0: sharp); a roughness with ENV_SPECULAR_SH
#endif
#define ENV_FROM_WORLD uEnvFromWorld
#define ENV_INTENSITY uEnvIntensity
#define ENV_MAX_LEVEL uEnvMaxLevel
#define ENV_BACKGROUND_LEVEL uBackgroundLevel
#define ENV_CLIP_TO_WORLD uClipToWorld
#endif

// The environment's reflected radiance at a surface point. Ambient occlusion darkens the environment
// light only (glTF 2.0 §3.9.3: it applies to indirect lighting); irradiance is clamped at 0 against SH
// ringing (docs/environment.md).
// reflectionNormal: the normal the specular reflection is taken about (n; KHR_materials_anisotropy's
// bent normal, anisotropy.glsl).
vec3 environmentLightAbout(MaterialInputs material, vec3 n, vec3 v, vec3 reflectionNormal, float occlusion) {
    vec3 irradianceOverPi = max(shIrradianceOverPi(ENV_FROM_WORLD * n), vec3(0.0f)) * ENV_INTENSITY;
    float NdotV = clamp(dot(n, v), MIN_N_DOT_V, 1.0f);
    vec2 dfg = texture(uDfg, vec2(NdotV, material.perceptualRoughness)).rg;
    vec3 reflected = ENV_FROM_WORLD * reflect(-v, reflectionNormal);
#ifdef ENV_SPECULAR_SH
    vec3 prefiltered = specularFromSh(reflected, material.perceptualRoughness) * ENV_INTENSITY;
#else
    vec3 prefiltered = textureLod(uEnvSpecular, reflected, material.perceptualRoughness * ENV_MAX_LEVEL).rgb * ENV_INTENSITY;
#endif
    return environmentTimesBrdf(material, irradianceOverPi, prefiltered, dfg) * occlusion;
}

vec3 environmentLight(MaterialInputs material, vec3 n, vec3 v, float occlusion) {
    return environmentLightAbout(material, n, v, n, occlusion);
}

#ifdef HAS_IRIDESCENCE
// environmentLightAbout from a BrdfPoint's Fresnel ends and diffuse weight (an iridescent point's:
// iridescence.glsl's environmentTimesBrdfAt) instead of the material's.
vec3 environmentLightAt(BrdfPoint p, float roughness, vec3 reflectionNormal, float occlusion) {
    vec3 irradianceOverPi = max(shIrradianceOverPi(ENV_FROM_WORLD * p.n), vec3(0.0f)) * ENV_INTENSITY;
    vec2 dfg = texture(uDfg, vec2(p.NdotV, roughness)).rg;
    vec3 reflected = ENV_FROM_WORLD * reflect(-p.v, reflectionNormal);
#ifdef ENV_SPECULAR_SH
    vec3 prefiltered = specularFromSh(reflected, roughness) * ENV_INTENSITY;
#else
    vec3 prefiltered = textureLod(uEnvSpecular, reflected, roughness * ENV_MAX_LEVEL).rgb * ENV_INTENSITY;
#endif
    return environmentTimesBrdfAt(p, irradianceOverPi, prefiltered, dfg) * occlusion;
}
#endif

#ifdef HAS_COAT
// The coat's share of the environment light (clearcoat.glsl's coatEnvironmentTimesBrdf): the radiance
// prefiltered at the coat's roughness around the reflection off the coat's normal, its DFG at N_c.V.
vec3 coatEnvironmentLight(CoatPoint c, float occlusion) {
    vec2 dfg = texture(uDfg, vec2(c.lobe.NdotV, c.perceptualRoughness)).rg;
    vec3 reflected = ENV_FROM_WORLD * reflect(-c.lobe.v, c.lobe.n);
#ifdef ENV_SPECULAR_SH
    vec3 prefiltered = specularFromSh(reflected, c.perceptualRoughness) * ENV_INTENSITY;
#else
    vec3 prefiltered = textureLod(uEnvSpecular, reflected, c.perceptualRoughness * ENV_MAX_LEVEL).rgb * ENV_INTENSITY;
#endif
    return coatEnvironmentTimesBrdf(c, prefiltered, dfg) * occlusion;
}
#endif

#ifdef HAS_SHEEN
// The sheen's share of the environment light (sheen.glsl's sheenEnvironmentTimesBrdf): the radiance
// prefiltered at the sheen roughness around the reflection off the base's normal (Filament's
// evaluateSheenIBL reads its GGX cube the same way; docs/shading.md says what that approximates).
vec3 sheenEnvironmentLight(SheenPoint s, vec3 n, vec3 v, float occlusion) {
    vec3 reflected = ENV_FROM_WORLD * reflect(-v, n);
#ifdef ENV_SPECULAR_SH
    vec3 prefiltered = specularFromSh(reflected, s.roughness) * ENV_INTENSITY;
#else
    vec3 prefiltered = textureLod(uEnvSpecular, reflected, s.roughness * ENV_MAX_LEVEL).rgb * ENV_INTENSITY;
#endif
    return sheenEnvironmentTimesBrdf(s, prefiltered) * occlusion;
}
#endif

#ifdef HAS_LAYERS
// The environment light under the layers, in light_loop.glsl's order: the base's (its reflection about
// the anisotropic bent normal with HAS_ANISOTROPY) scaled by each layer's weight towards the eye, plus
// the layer's own share.
vec3 layeredEnvironmentLight(MaterialInputs material, BrdfPoint point, float occlusion, SurfaceLayers layers) {
    vec3 n = point.n, v = point.v;
    vec3 reflectionNormal = n;
#ifdef HAS_ANISOTROPY
    reflectionNormal = anisotropicBentNormal(layers.anisotropy, point, material.perceptualRoughness);
#endif
#ifdef HAS_IRIDESCENCE
    // The split sum from the point's (iridescent) Fresnel ends: iridescence.glsl's environmentTimesBrdfAt.
    vec3 radiance = environmentLightAt(point, material.perceptualRoughness, reflectionNormal, occlusion);
#else
    vec3 radiance = environmentLightAbout(material, n, v, reflectionNormal, occlusion);
#endif
#ifdef HAS_SHEEN
    radiance = radiance * layers.sheen.baseWeight + sheenEnvironmentLight(layers.sheen, n, v, occlusion);
#endif
#ifdef HAS_COAT
    radiance = radiance * layers.coat.baseWeight + coatEnvironmentLight(layers.coat, occlusion);
#endif
    return radiance;
}
#endif

#ifdef ENV_BACKGROUND
// The environment seen through a pixel of a `size` image (no surface there).
vec3 environmentBackground(ivec2 pixel, vec2 size, bool orthographic, vec3 viewForward) {
    vec3 direction = viewForward;
    if (!orthographic) {
        vec2 ndc = (vec2(pixel) + 0.5f) / size * 2.0f - 1.0f;
        vec4 onNearPlane = ENV_CLIP_TO_WORLD * vec4(ndc, 1.0f, 1.0f);
        direction = normalize(onNearPlane.xyz / onNearPlane.w);
    }
#ifdef ENV_SPECULAR_SH
    return specularFromSh(ENV_FROM_WORLD * direction, ENV_BACKGROUND_LEVEL) * ENV_INTENSITY;
#else
    return textureLod(uEnvSpecular, ENV_FROM_WORLD * direction, ENV_BACKGROUND_LEVEL).rgb * ENV_INTENSITY;
#endif
}
#endif

#endif  // NACRE_ENVIRONMENT_LIGHT_GLSL
