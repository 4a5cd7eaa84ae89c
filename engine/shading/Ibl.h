#pragma once
// Image-based lighting: the split-sum combination (shaders/include/ibl.glsl) and the DFG table it
// reads (Karis 2013, "Real Shading in Unreal Engine 4", with the height-correlated Smith visibility
// of brdf.glsl).

#include "shading/GlslTypes.h"
#include "shading/MaterialInputs.h"

#include <vector>

namespace nacre::shading {

vec3 environmentTimesBrdf(MaterialInputs m, vec3 irradianceOverPi, vec3 prefilteredRadiance, vec2 dfg);

// (A, B) with integral of f_spec cos over the hemisphere = F0 A + F90 B, for the GGX BRDF with
// Schlick Fresnel at this N.V and perceptual roughness, by importance sampling the GGX distribution
// with `samples` Hammersley points.
vec2 integrateDfg(float NdotV, float perceptualRoughness, int samples);

// A size x size table of integrateDfg at texel centers: column i has N.V = (i + 0.5) / size, row j
// perceptual roughness (j + 0.5) / size. Row-major, RG.
std::vector<vec2> computeDfgTable(int size, int samples);

// GGX importance sample: the half vector for the Hammersley point (u1, u2) around +Z.
vec3 importanceSampleGgx(vec2 xi, float alpha);
vec2 hammersley(unsigned i, unsigned count);

} // namespace nacre::shading
