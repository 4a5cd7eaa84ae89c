#pragma once
// KHR_materials_iridescence: a thin dielectric film over the base, whose interference colors the
// specular reflection (Belcour and Barla 2017's thin-film Fresnel as the extension's README gives it).
// The material reflects F = mix(F_Schlick(F0, F90, V.H), F_film(N.V), iridescence), folded into the
// BrdfPoint's Fresnel ends (F_film does not depend on V.H), so that every lobe reading them is
// iridescent. GLSL twin: shaders/include/iridescence.glsl (same text; docs/shading.md).

#include "shading/Brdf.h"

namespace nacre::shading {

// The XYZ sensitivities' Fourier transform at an optical path difference (nm) and phase shift, in
// linear sRGB.
vec3 iridescenceSensitivity(float opticalPathDifference, vec3 shift);
// The reflectance of a film (index filmIor, thickness in nm) between air and a base of F0 baseF0, at
// cosTheta1 in air.
vec3 iridescenceFresnel(float filmIor, float cosTheta1, float thickness, vec3 baseF0);
// p with its Fresnel ends mixed towards the film's reflectance by factor (0, or thickness 0: p).
BrdfPoint iridescentBrdfPoint(BrdfPoint p, MaterialInputs m, float factor, float filmIor, float thickness);
// The environment's split sum from p's Fresnel ends and diffuse weight (Ibl.h's environmentTimesBrdf
// for a point without a film).
vec3 environmentTimesBrdfAt(BrdfPoint p, vec3 irradianceOverPi, vec3 prefilteredRadiance, vec2 dfg);

} // namespace nacre::shading
