#pragma once
// The binary glTF container (glTF 2.0 §4.4 "Binary glTF Layout"), checked before tinygltf sees it:
// tinygltf 2.7 trusts a chunk's length a little too much (it does not count the BIN chunk header).

#include "LoadContext.h"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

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

// A GLB of `json` (padded with spaces to 4 bytes, §4.4.3.1) and `bin` (a whole number of 4-byte words,
// as parseGlbContainer requires; none when empty): the container the loader hands tinygltf when it
// changed a GLB's JSON (dracoIndexViewsForTinygltf).
std::vector<std::uint8_t> buildGlb(std::string_view json, std::span<const std::uint8_t> bin);

} // namespace nacre::scene::gltf
