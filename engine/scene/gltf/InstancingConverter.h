#pragma once
// EXT_mesh_gpu_instancing: a node's per-instance TRANSLATION, ROTATION and SCALE accessors read into
// one matrix per instance (Node::instances). Attributes the extension leaves to applications (names
// starting with '_') are ignored.

#include "AccessorReader.h"
#include "LoadContext.h"
#include "scene/Scene.h"

#include <tiny_gltf.h>

namespace nacre::scene::gltf {

void convertInstancing(const tinygltf::Model& model, std::vector<Node>& nodes, const AccessorReader& reader,
                       const LoadContext& context);

} // namespace nacre::scene::gltf
