#pragma once
// Skins (glTF 2.0 §3.7.3): joints and inverse bind matrices, and the checks that tie a skinned
// mesh's JOINTS_n values to its skin.

#include "AccessorReader.h"
#include "LoadContext.h"
#include "scene/Scene.h"

#include <tiny_gltf.h>

namespace nacre::scene::gltf {

std::vector<Skin> convertSkins(const tinygltf::Model& model, const AccessorReader& reader,
                               const LoadContext& context);

// After meshes, nodes and skins are converted: every weighted JOINTS_n value of a primitive drawn with
// a skin names one of that skin's joints (an error otherwise), a joint index with weight 0 that does
// not is set to 0 (the GPU reads it anyway), and a skinned node whose primitives have no JOINTS_0 is
// drawn unskinned (a warning). Node morph weights must have one entry per target of the node's mesh.
void checkSkinnedMeshes(Scene& scene, const LoadContext& context);

} // namespace nacre::scene::gltf
