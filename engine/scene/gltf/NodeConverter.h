#pragma once
// Cameras (§3.10), KHR_lights_punctual lights, the node hierarchy (§3.5) and scenes.

#include "LoadContext.h"
#include "scene/Scene.h"

#include <tiny_gltf.h>

namespace nacre::scene::gltf {

std::vector<Camera> convertCameras(const tinygltf::Model& model, const LoadContext& context);
std::vector<Light> convertLights(const tinygltf::Model& model, const LoadContext& context);

// Nodes with their local matrices; checks every index they hold and that the hierarchy is a forest
// (no cycles, no node with two parents: §3.5.3 "disjoint strict trees") no deeper than `maxDepth`
// levels (LoadLimits::maxNodeDepth).
std::vector<Node> convertNodes(const tinygltf::Model& model, int maxDepth, LoadContext& context);

// Scenes and the default scene (the file's `scene`, or 0).
void convertScenes(const tinygltf::Model& model, Scene& scene, LoadContext& context);

} // namespace nacre::scene::gltf
