#pragma once
// KHR_materials_pbrSpecularGlossiness (archived by Khronos) converted to the metallic-roughness model
// at load, so that the G-buffer, the forward path and every AOV see one material model.
//
// The conversion is Khronos' own, from the archived extension's "convert-between-workflows" example
// (three.pbrUtilities.js): the metallic solved from the perceived brightness of diffuse and specular
// against a dielectric F0 of 0.04, the base color blended between what the diffuse and what the
// specular imply by metallic², roughness = 1 - glossiness. It is not exact: a specular-glossiness
// material can give a dielectric any specular color, which metallic-roughness cannot (its F0 is
// 0.04 or the base color). docs/scene.md gives the error measured on SpecGlossVsMetalRough, whose
// bottle is authored in both models.
//
// A material is converted when it has the extension and no authored metallic-roughness values (no
// pbrMetallicRoughness texture, default factors): a file that gives both (BoomBox) keeps its
// authored metallic-roughness, which needs no conversion error.
#include "scene/Scene.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace nacre::scene {

struct MetallicRoughnessValues {
    glm::vec3 baseColor{1.0f}; // linear
    float opacity = 1.0f;
    float metallic = 0.0f;
    float roughness = 1.0f;
};

// One texel or one set of factors: linear diffuse and specular colors, opacity, glossiness.
MetallicRoughnessValues toMetallicRoughness(const glm::vec3& diffuse, float opacity,
                                            const glm::vec3& specular, float glossiness);

// Converts every material that has Material::specularGlossiness and no authored metallic-roughness:
// factors only, or its textures baked into a new base color image (sRGB) and metallic-roughness image
// (G roughness, B metallic) at the larger of the two source sizes, appended to scene.images and
// scene.textures. Returns how many it converted; appends a warning per material where the two source
// textures use different TEXCOORD sets or transforms (the specular-glossiness one is then ignored and
// its factors used).
std::size_t convertSpecularGlossiness(Scene& scene, std::vector<std::string>& warnings);

} // namespace nacre::scene
