#pragma once
// glTF meshes (§3.7.2 "Meshes") to scene::Mesh: attributes read through AccessorReader, indices
// validated against the vertex count, strips and fans turned into triangle lists, line loops and strips
// into line lists.

#include "AccessorReader.h"
#include "LoadContext.h"
#include "scene/Scene.h"

#include <tiny_gltf.h>

namespace nacre::scene::gltf {

Mesh convertMesh(const tinygltf::Model& model, std::size_t meshIndex, const AccessorReader& reader,
                 LoadContext& context);

// §3.7.2.1 topology to a triangle list; degenerate triangles (two equal indices, which strips use as
// joints) are dropped. Exposed for tests.
std::vector<std::uint32_t> triangleStripToList(const std::vector<std::uint32_t>& strip);
std::vector<std::uint32_t> triangleFanToList(const std::vector<std::uint32_t>& fan);
// LINE_STRIP (and LINE_LOOP with `loop`: the last vertex joined to the first) to a line list.
std::vector<std::uint32_t> lineStripToList(const std::vector<std::uint32_t>& strip, bool loop);

} // namespace nacre::scene::gltf
