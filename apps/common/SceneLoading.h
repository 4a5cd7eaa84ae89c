#pragma once
// From a file name to a scene ready to upload: load, complete the vertex data (flat normals,
// tangents), choose the glTF scene and flatten its node tree.

#include "scene/Scene.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace nacre::app {

struct LoadedScene {
    scene::Scene scene;
    scene::FlatScene flat;
    double loadMs = 0.0;    // parsing, buffers and image decoding
    double prepareMs = 0.0; // normals, tangents, flattening
    std::vector<std::string> warnings;
};

// Throws scene::LoadError for an invalid file and std::out_of_range for a scene index the file lacks
// (both with a message naming the file).
// Displacement (docs/displacement.md) may make at most `maxTriangles` triangles (else LoadError, before
// any allocation); its progress goes to stderr when a primitive takes over a second.
LoadedScene loadScene(const std::filesystem::path& file, std::optional<int> sceneIndex,
                      std::uint64_t maxTriangles = 20'000'000);

} // namespace nacre::app
