#pragma once
// From a file name to a scene ready to upload: load, complete the vertex data (flat normals,
// tangents), choose the glTF scene and flatten its node tree. Beside it, what nacre-shot and the
// viewer must do alike to light that scene: the environment map of --env, and the default light.

#include "environment/EnvironmentMap.h"
#include "geometry/Displacement.h"
#include "render/CameraView.h"
#include "render/GpuEnvironment.h"
#include "render/LightData.h"
#include "scene/Gltf.h"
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
// `limits`: what the file may ask for (scene::LoadLimits, nacre-shot's --max-* options).
LoadedScene loadScene(const std::filesystem::path& file, std::optional<int> sceneIndex,
                      std::uint64_t maxTriangles = geometry::kDefaultMaxTriangles,
                      const scene::LoadLimits& limits = {});

// The GPU memory a scene's upload would take, estimated from its images (RGBA8 with mipmaps, once per
// image) and vertex and index data, before any of it is uploaded.
std::uint64_t estimatedGpuBytes(const scene::Scene& scene);

// Refuses (scene::LoadError naming --max-gpu-bytes) a scene whose estimatedGpuBytes exceeds `limit`.
void checkGpuBytes(const std::filesystem::path& file, const scene::Scene& scene, std::uint64_t limit);

// The process's peak resident memory so far (getrusage's ru_maxrss), in bytes.
std::uint64_t peakMemoryBytes();

// --env FILE (none when `file` is empty): environment::loadEnvironmentMap, which throws for an
// unreadable map (bad input); texels that were NaN, infinite or negative, replaced, are counted on
// stderr as "PROGRAM: warning: FILE: N texel channel(s) were NaN, infinite or negative (...): replaced".
std::optional<environment::EnvironmentMap> loadEnvironment(const std::filesystem::path& file,
                                                           std::uint64_t maxPixels, const char* program);

// The environment's preprocessing cache could not be written (EnvironmentStats::cacheNotWritten): says
// so once on stderr, "PROGRAM: warning: cannot write the environment cache in FOLDER: ...".
void warnIfCacheNotWritten(const render::EnvironmentStats& stats, const char* program);

// The default-light policy: an environment lights the scene by itself, so only a frame with neither
// lights nor an environment gets the default directional light (made from `view`, so that it follows
// the camera), and only when `defaultLight` (no --no-default-light). Returns whether it was added.
bool addDefaultLight(render::LightSet& lights, const render::CameraView& view, bool defaultLight,
                     bool hasEnvironment);

} // namespace nacre::app
