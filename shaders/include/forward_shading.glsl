// The forward path's shading (gbuffer.frag with FORWARD): the material gbuffer.frag evaluated, lit
// at once by the same light loop (light_loop.glsl) and display transform (display.glsl) as the
// deferred lighting pass, in the same order (emission, every light in index order, then the
// environment term with HAS_ENVIRONMENT, environment_light.glsl). No tiled culling: every light is
// evaluated at every shaded fragment. The background is env_background.frag's pass.
#ifndef NACRE_FORWARD_SHADING_GLSL
#define NACRE_FORWARD_SHADING_GLSL

#include "include/brdf.glsl"
#include "include/lights.glsl"
#include "include/light_loop.glsl"
#include "include/display.glsl"
#ifdef HAS_ENVIRONMENT
#include "include/environment_light.glsl"
#endif

uniform bool uOrthographic;
uniform vec3 uViewForward;  // camera's -Z in world space (orthographic view direction)

layout(location = 0) out vec4 outColor;

#ifdef HAS_LAYERS
// The layers' values as gbuffer.frag evaluated them (WRITE_COAT, WRITE_SHEEN), clamped as the G-buffer
// stores them but not quantized.
struct LayerInputs {
#ifdef HAS_COAT
    vec2 coatFactorRoughness;
    vec3 coatNormal;
#endif
#ifdef HAS_SHEEN
    vec4 sheenColorRoughness;
#endif
#ifdef HAS_ANISOTROPY
    vec4 anisotropy;  // direction (unit), strength
#endif
#ifdef HAS_IRIDESCENCE
    vec3 iridescence;  // factor, film index, thickness (nm)
#endif
};
#endif

void shadeForward(vec3 position, vec3 n, MaterialInputs material, vec3 emission, float occlusion
#ifdef HAS_LAYERS
                  , LayerInputs inputs
#endif
) {
    // The eye is at the origin of camera-relative space; an orthographic view looks along one axis.
    vec3 v = uOrthographic ? -uViewForward : normalize(-position);
    BrdfPoint point = prepareBrdfPoint(material, n, v);
    vec3 radiance = vec3(0.0);
#ifdef HAS_LAYERS
    // gbuffer_read.glsl's readLayers from the unquantized values.
    SurfaceLayers layers;
#if !defined(HAS_ANISOTROPY) && !defined(HAS_SHEEN) && !defined(HAS_COAT)
    layers.unused = 0.0f;  // the film alone: the placeholder (light_loop.glsl)
#endif
#ifdef HAS_IRIDESCENCE
    point = iridescentBrdfPoint(point, material, inputs.iridescence.x, inputs.iridescence.y, inputs.iridescence.z);
#endif
#ifdef HAS_ANISOTROPY
    layers.anisotropy =
        prepareAnisotropyPoint(inputs.anisotropy.xyz, inputs.anisotropy.w, material.perceptualRoughness, point);
#endif
#ifdef HAS_SHEEN
    float sheenRoughness = clamp(inputs.sheenColorRoughness.a, MIN_SHEEN_ROUGHNESS, 1.0);
    layers.sheen = prepareSheenPoint(inputs.sheenColorRoughness.rgb, inputs.sheenColorRoughness.a, point,
                                     sheenAlbedo(point.NdotV, sheenRoughness));
#endif
#ifdef HAS_COAT
    layers.coat = prepareCoatPoint(inputs.coatFactorRoughness.x, inputs.coatFactorRoughness.y, inputs.coatNormal, v);
#endif
    radiance += emission * layersBaseWeight(layers);  // under the coat and the sheen
#else
    radiance += emission;
#endif
    for (int i = 0; i < LIGHT_LOOP_COUNT; ++i)
#ifdef HAS_LAYERS
        radiance += lightContribution(lightAt(i), point, layers, position);
#else
        radiance += lightContribution(lightAt(i), point, position);
#endif
#ifdef HAS_ENVIRONMENT
#ifdef HAS_LAYERS
    radiance += layeredEnvironmentLight(material, point, occlusion, layers);
#else
    radiance += environmentLight(material, n, v, occlusion);
#endif
#endif
    outColor = display(radiance);
#ifdef KEEP_RADIANCE
    outRadiance = linearRadiance(radiance);
#endif
}

// Lines and points without normals (UNLIT, render/UnlitPass.h): their color is the radiance.
void shadeUnlit(vec3 color) {
    outColor = display(color);
#ifdef KEEP_RADIANCE
    outRadiance = linearRadiance(color);
#endif
}

#endif  // NACRE_FORWARD_SHADING_GLSL
