// Fuzz target: the Draco decoder behind scene/gltf/DracoMesh.h (Debian's libdraco, through Nacre's
// wrapper): the bytes of one KHR_draco_mesh_compression buffer view. The first byte picks the
// attribute ids tried (0..7 always, and the byte itself); the rest is the Draco stream. A
// std::runtime_error is Draco refusing the stream; anything else is a finding.
#include "scene/gltf/DracoMesh.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

using nacre::scene::gltf::DracoMesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::uint32_t extraId = data[0];
    try {
        const DracoMesh mesh(data + 1, size - 1);
        std::uint32_t corners[3];
        for (std::size_t t = 0; t < mesh.triangles(); ++t)
            if (mesh.triangle(t, corners))
                for (const std::uint32_t c : corners)
                    if (c >= mesh.points()) __builtin_trap(); // the wrapper promises checked indices
        std::vector<std::uint8_t> out;
        for (std::uint32_t id = 0; id <= 8; ++id) {
            const std::uint32_t uniqueId = id == 8 ? extraId : id;
            const int components = mesh.components(uniqueId);
            if (components <= 0) continue;
            for (const auto type : {DracoMesh::Component::Float, DracoMesh::Component::Uint8,
                                    DracoMesh::Component::Uint16, DracoMesh::Component::Int16})
                if (mesh.values(uniqueId, type, components, out) &&
                    out.size() % static_cast<std::size_t>(components) != 0)
                    __builtin_trap();
            (void)DracoMesh::quantizationStep(data + 1, size - 1, uniqueId);
        }
    } catch (const std::runtime_error&) {
    }
    return 0;
}
