#pragma once
// glTF images, samplers, textures (§3.8) and materials (§3.9) with the KHR material extensions Nacre
// supports: KHR_materials_emissive_strength, KHR_materials_ior, KHR_materials_specular, and
// KHR_texture_transform on every texture reference.

#include "LoadContext.h"
#include "scene/Scene.h"

#include <tiny_gltf.h>

namespace nacre::scene::gltf {

// Moves the decoded pixels out of `model`; an image tinygltf could not read is a LoadError.
// `undecoded`: per image, left empty on purpose (DocumentSummary::basisuOnlyImages); such an image
// becomes an Image of size 0, which no texture references.
std::vector<Image> convertImages(tinygltf::Model& model, const std::vector<bool>& undecoded,
                                 const LoadContext& context);
std::vector<Sampler> convertSamplers(const tinygltf::Model& model, const LoadContext& context);
std::vector<Texture> convertTextures(const tinygltf::Model& model, LoadContext& context);
std::vector<Material> convertMaterials(const tinygltf::Model& model, const std::vector<Texture>& textures,
                                       LoadContext& context);

} // namespace nacre::scene::gltf
