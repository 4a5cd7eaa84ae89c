#pragma once
// Animations (glTF 2.0 §3.11): samplers read from their accessors in double, channels checked against
// the nodes they drive.

#include "AccessorReader.h"
#include "LoadContext.h"
#include "scene/Scene.h"

#include <tiny_gltf.h>

namespace nacre::scene::gltf {

// Needs the scene's nodes and meshes (a weights channel has one value per morph target of its node's
// mesh). A channel whose path Nacre does not drive (an extension's) or that targets a node given by a
// matrix (§3.11 forbids it) is left out with a warning.
std::vector<Animation> convertAnimations(const tinygltf::Model& model, const Scene& scene,
                                         const AccessorReader& reader, const LoadContext& context);

} // namespace nacre::scene::gltf
