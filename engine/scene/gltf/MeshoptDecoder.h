#pragma once
// EXT_meshopt_compression (https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Vendor/
// EXT_meshopt_compression): a buffer view's bytes stored compressed in another buffer, decoded by
// Debian's libmeshoptimizer (the format's reference decoder). Vertex attributes (mode ATTRIBUTES),
// triangle indices (TRIANGLES) and index sequences (INDICES), with the OCTAHEDRAL, QUATERNION and
// EXPONENTIAL filters; the compression itself is lossless, the filters are the quantization the file
// declares.
//
// decodeMeshoptViews runs before anything reads a buffer view: each compressed view gets a new buffer
// holding its decoded bytes (count * byteStride of them) and points at it, so that AccessorReader reads
// it like any other view. A LoadError names the view for: a source buffer out of range or too short, a
// byteStride or count the mode does not allow, a decoded size over the loader's limit, data the
// decoder rejects, an unknown mode or filter.

#include "LoadContext.h"

#include <optional>
#include <string>
#include <string_view>
#include <tiny_gltf.h>

namespace nacre::scene::gltf {

inline constexpr const char* MESHOPT_EXTENSION = "EXT_meshopt_compression";

// The most bytes one compressed view may decode to (1 GiB): the declared count and stride alone decide
// the allocation, before any data is read.
inline constexpr std::uint64_t MAX_MESHOPT_VIEW_BYTES = std::uint64_t(1) << 30;

// tinygltf 2.7 refuses a buffer with no uri outside a GLB's first buffer, which a fallback buffer of
// the extension is (its bytes exist only compressed). The JSON returned gives each such buffer a data
// uri of four zero bytes, only to get through tinygltf (the precheck has checked the views against
// the declared lengths); decodeMeshoptViews gives every view over it its decoded bytes.
// nullopt when no buffer needs it.
std::optional<std::string> meshoptFallbacksForTinygltf(std::string_view json);

// Decodes every buffer view that has the extension; returns how many it decoded.
std::size_t decodeMeshoptViews(tinygltf::Model& model, const LoadContext& context);

} // namespace nacre::scene::gltf
