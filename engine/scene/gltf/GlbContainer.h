#pragma once
// The binary glTF container (glTF 2.0 §4.4 "Binary glTF Layout"), checked before tinygltf sees it:
// tinygltf 2.7 trusts a chunk's length a little too much (it does not count the BIN chunk header).

#include "LoadContext.h"

#include <cstdint>
#include <span>
#include <string_view>

namespace nacre::scene::gltf {

inline constexpr std::uint32_t kGlbMagic = 0x46546C67; // "glTF", little endian

struct GlbChunks {
    std::string_view json;
    std::span<const std::uint8_t> bin; // empty when the file has no BIN chunk
};

// True when the bytes start with the GLB magic (the file extension is only a hint).
bool startsWithGlbMagic(std::span<const std::uint8_t> bytes);

// Throws LoadError (bad magic, version, length, truncated or misordered chunks).
GlbChunks parseGlbContainer(std::span<const std::uint8_t> bytes, const LoadContext& context);

} // namespace nacre::scene::gltf
