#pragma once
// KHR_draco_mesh_compression (https://github.com/KhronosGroup/glTF/tree/main/extensions/2.0/Khronos/
// KHR_draco_mesh_compression): a primitive's indices and attributes compressed into one buffer view,
// decoded by Debian's libdraco (the Draco project's own decoder).
//
// decodeDracoPrimitives runs before the meshes are converted and rewrites the model in place: each
// compressed primitive gets new accessors over new buffers holding the decoded indices (UNSIGNED_INT)
// and attributes (the component type its accessor declares: FLOAT for dequantized positions, normals
// and texture coordinates, the integer type for JOINTS), so that the rest of the loader reads them
// through AccessorReader's checks as it reads any primitive. The accessors the file declared are left
// alone (another primitive may share them).
//
// Every inconsistency is a LoadError naming the primitive: a bad bufferView index or byte range, data
// Draco cannot decode (truncated or corrupted), a point cloud instead of a triangle mesh, an attribute
// id the compressed mesh lacks, a component count or a vertex or index count other than the
// accessor's (the extension requires the decoded counts to match the accessors).

#include "LoadContext.h"

#include <optional>
#include <string>
#include <string_view>
#include <tiny_gltf.h>

namespace nacre::scene::gltf {

// The name of the extension, as extensionsUsed spells it.
inline constexpr const char* DRACO_EXTENSION = "KHR_draco_mesh_compression";

// tinygltf 2.7 refuses a primitive's index accessor without a bufferView, which a compressed
// primitive's is (its indices are in the compressed view; glTF 2.0 §3.6.2.1 allows it). The JSON
// returned points each such accessor at its primitive's compressed view, only to get through
// tinygltf: decodeDracoPrimitives gives the primitive new index data before anything reads them.
// nullopt when no accessor needs it (every file without the extension).
std::optional<std::string> dracoIndexViewsForTinygltf(std::string_view json);

// Decodes every primitive that has the extension; returns how many it decoded.
std::size_t decodeDracoPrimitives(tinygltf::Model& model, const LoadContext& context);

} // namespace nacre::scene::gltf
