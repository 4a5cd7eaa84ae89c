#ifndef NACRE_IBL_GLSL
#define NACRE_IBL_GLSL
// Environment light times the BRDF, for one pixel: the split-sum approximation (Karis 2013, "Real
// Shading in Unreal Engine 4"): the specular integral is the GGX-prefiltered radiance (a cube map
// level per roughness) times the directional albedo F0 A + F90 B (the DFG table), and the diffuse
// term is the albedo times the SH irradiance over pi, weighted as brdf.glsl weights the diffuse
// lobe: by one minus the specular reflectance (glTF 2.0 Appendix B's fresnel_mix, integrated).
// CPU twin: shading::environmentTimesBrdf (engine/shading/Ibl.cpp, same text).
#include "include/brdf.glsl"

vec3 environmentTimesBrdf(MaterialInputs m, vec3 irradianceOverPi, vec3 prefilteredRadiance, vec2 dfg) {
    vec3 dielectricAlbedo = m.specularWeight * m.dielectricF0 * dfg.x + vec3(m.specularWeight * dfg.y);
    vec3 metalAlbedo = m.baseColor * dfg.x + vec3(dfg.y);
    vec3 dielectric = prefilteredRadiance * dielectricAlbedo +
                      (1.0f - maxOfComponents(dielectricAlbedo)) * m.baseColor * irradianceOverPi;
    vec3 metal = prefilteredRadiance * metalAlbedo;
    return mix(dielectric, metal, clamp(m.metallic, 0.0f, 1.0f));
}

#endif
