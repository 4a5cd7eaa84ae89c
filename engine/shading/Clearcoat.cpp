#include "shading/Clearcoat.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/clearcoat.glsl.

float clearcoatFresnel(float cosine) {
    float x = clamp(1.0f - cosine, 0.0f, 1.0f);
    float x2 = x * x;
    return CLEARCOAT_F0 + (1.0f - CLEARCOAT_F0) * (x2 * x2 * x);
}

CoatPoint prepareCoatPoint(float clearcoat, float perceptualRoughness, vec3 n, vec3 v) {
    MaterialInputs coat;
    coat.baseColor = vec3(0.0f);
    coat.metallic = 0.0f;
    coat.perceptualRoughness = perceptualRoughness;
    coat.dielectricF0 = vec3(CLEARCOAT_F0);
    coat.specularWeight = 1.0f;
    CoatPoint c;
    c.lobe = prepareBrdfPoint(coat, n, v);
    c.perceptualRoughness = perceptualRoughness;
    c.weight = clamp(clearcoat, 0.0f, 1.0f);
    c.baseWeight = 1.0f - c.weight * clearcoatFresnel(c.lobe.NdotV);
    return c;
}

// The coat's lobe times the cosine for one light of unit irradiance: weight F_c(V.H) V D (N_c.L). Grey:
// the coat is a colorless dielectric.
float coatTimesCosineAt(CoatPoint c, vec3 l) {
    return c.weight * brdfTimesCosineAt(c.lobe, l).x;
}

// The coated response to one light: the base's under the coat, plus the coat's lobe.
vec3 coatedBrdfTimesCosineAt(BrdfPoint p, CoatPoint c, vec3 l) {
    return brdfTimesCosineAt(p, l) * c.baseWeight + vec3(coatTimesCosineAt(c, l));
}

// The coat's share of the environment light (split sum, as ibl.glsl's): the radiance prefiltered at the
// coat's roughness around its reflection, times its directional albedo F0 A + F90 B (the DFG table at
// N_c.V and the coat's roughness), times the weight.
vec3 coatEnvironmentTimesBrdf(CoatPoint c, vec3 prefilteredRadiance, vec2 dfg) {
    return prefilteredRadiance * (c.weight * (CLEARCOAT_F0 * dfg.x + dfg.y));
}

} // namespace nacre::shading
