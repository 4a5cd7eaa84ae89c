#pragma once
// The terms of the glTF 2.0 BRDF (glTF 2.0 specification, Appendix B), one function each, as in the
// Khronos glTF Sample Viewer (source/Renderer/shaders/brdf.glsl). GLSL twins: shaders/include/brdf.glsl.

#include "shading/GlslTypes.h"

namespace nacre::shading {

// alpha = perceptualRoughness^2 (Appendix B.2: "alpha = roughness^2"), with perceptualRoughness first
// clamped to [MIN_PERCEPTUAL_ROUGHNESS, 1].
float alphaFromPerceptualRoughness(float perceptualRoughness);

// Trowbridge-Reitz / GGX normal distribution (Appendix B; Walter et al. 2007 eq. 33):
//     D = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2)
// alpha is clamped to at least MIN_PERCEPTUAL_ROUGHNESS^2, so D is finite for any input.
float D_GGX(float NdotH, float alpha);

// Height-correlated Smith visibility, V = G2 / (4 N.L N.V) (Heitz 2014, "Understanding the
// Masking-Shadowing Function in Microfacet-Based BRDFs", JCGT 3(2); the Sample Viewer's V_GGX):
//     V = 0.5 / (N.L sqrt(N.V^2 (1 - alpha^2) + alpha^2) + N.V sqrt(N.L^2 (1 - alpha^2) + alpha^2))
// Returns 0 when both N.L and N.V are 0 (the denominator vanishes).
float V_SmithGGXCorrelated(float NdotV, float NdotL, float alpha);

// Schlick's Fresnel (Schlick 1994, eq. 15): F = f0 + (f90 - f0) (1 - V.H)^5.
vec3 F_Schlick(vec3 f0, vec3 f90, float VdotH);

// Lambert's diffuse BRDF (Appendix B): color / pi.
vec3 diffuseLambert(vec3 color);

// max(c.x, c.y, c.z) (the spec's max_value).
float maxOfComponents(vec3 c);

} // namespace nacre::shading
