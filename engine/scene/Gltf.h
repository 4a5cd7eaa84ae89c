#pragma once
// The glTF 2.0 loader (.gltf and .glb, through tinygltf; images through OpenImageIO).

#include "scene/Scene.h"

#include <cstdint>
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

// What one file may ask for, checked before it is allocated (docs/reliability.md): a hostile file's
// image header or buffer length can claim gigabytes. Exceeding one is a LoadError naming the limit and
// the nacre-shot option that raises it. The defaults let every Khronos sample model through and keep
// a small file's peak memory well under 2 GiB.
struct LoadLimits {
    std::uint64_t maxImagePixels = std::uint64_t{8192} * 8192; // one texture (--max-image-pixels)
    std::uint64_t maxTotalImagePixels =
        std::uint64_t{100} * 1000 * 1000;                  // all of them (--max-total-image-pixels)
    std::uint64_t maxBufferBytes = std::uint64_t{1} << 30; // the buffers' byteLength sum (--max-buffer-bytes)
    int maxNodeDepth = 1024;                               // nodes from a root to a leaf (--max-node-depth)
    // The bytes the accessors decode to, counted at every read: an accessor shared by many primitives
    // or morph targets (or one without a bufferView, all zeros) is counted at each use, so that a small
    // file cannot decode to gigabytes before the GPU estimate sees it (--max-accessor-bytes).
    std::uint64_t maxAccessorBytes = std::uint64_t{512} << 20;
};

struct LoadOptions {
    // Warnings (ignored optional extensions, BLEND drawn opaque, ...) are stored in Scene::warnings;
    // the apps print them to stderr.
    LoadLimits limits;
};

// Loads a .gltf or .glb file. Every uri (buffers, images) must resolve inside the model's folder;
// data: uris are decoded. Throws LoadError on any invalid input, never returns a half-filled scene.
Scene loadGltf(const std::filesystem::path& file, const LoadOptions& options = {});

} // namespace nacre::scene
