// Fuzz target: the whole glTF loader (scene::loadGltf), from the file's first byte to the flattened
// Scene: the JSON pre-check, tinygltf's parse, data: uris, images (PNG, JPEG), accessors, meshes,
// Draco and meshopt decoding, skins, animations, instancing, the limits. Built twice: fuzz-gltf
// writes the input as a .gltf (JSON), fuzz-glb as a .glb (the binary container).
//
// A LoadError is the loader refusing the input, which is correct; anything else escaping (another
// exception, a crash, a sanitizer report, a leak, a hang past -timeout, memory past -rss_limit_mb) is a
// finding.
#include "FuzzInput.h"
#include "scene/Gltf.h"

#include <cstddef>
#include <cstdint>

#ifndef NACRE_FUZZ_EXTENSION
#error "NACRE_FUZZ_EXTENSION (\".gltf\" or \".glb\") must be defined"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = nacre::fuzz::writeInput(data, size, NACRE_FUZZ_EXTENSION);
    try {
        const nacre::scene::Scene scene = nacre::scene::loadGltf(file);
        (void)scene;
    } catch (const nacre::scene::LoadError&) {
    }
    return 0;
}
