#pragma once
// The glTF 2.0 loader (.gltf and .glb, through tinygltf; images through OpenImageIO).

#include "scene/Scene.h"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace nacre::scene {

// Thrown for any input that is not a valid glTF Nacre can render. what() reads
// "<file>: <what is wrong> (<where: e.g. accessors[3], meshes[0].primitives[1].indices>)".
class LoadError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct LoadOptions {
    // Warnings (ignored optional extensions, BLEND drawn opaque, ...) are stored in Scene::warnings;
    // the apps print them to stderr.
};

// Loads a .gltf or .glb file. Every uri (buffers, images) must resolve inside the model's folder;
// data: uris are decoded. Throws LoadError on any invalid input, never returns a half-filled scene.
Scene loadGltf(const std::filesystem::path& file, const LoadOptions& options = {});

} // namespace nacre::scene
