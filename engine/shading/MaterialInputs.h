#pragma once
// What the BRDF needs to know about a surface point: the glTF metallic-roughness material (glTF 2.0
// §3.9.2) after texturing, with KHR_materials_ior / KHR_materials_specular folded into dielectricF0 and
// specularWeight. Same struct, same field order, in shaders/include/brdf.glsl.

#include "shading/GlslTypes.h"

namespace nacre::shading {

struct MaterialInputs {
    vec3 baseColor{1.0f};  // linear RGB; the F0 of metals, the albedo of dielectrics
    float metallic = 1.0f; // glTF metallicFactor default
    float perceptualRoughness = 1.0f;
    vec3 dielectricF0{0.04f};    // dielectricF0FromIor(ior, specularColor); 0.04 for ior 1.5
    float specularWeight = 1.0f; // KHR_materials_specular specularFactor * specularTexture.a
};

} // namespace nacre::shading
