#include "InstancingConverter.h"

#include "ExtensionValues.h"
#include "math/DoubleTransform.h"

#include <cmath>
#include <optional>

namespace nacre::scene::gltf {
namespace {

// One attribute's values, or nothing when absent; `count` is checked against the other attributes'.
std::optional<std::vector<float>> readAttribute(const tinygltf::Value& attributes, const char* name,
                                                int components, const AccessorReader& reader,
                                                const LoadContext& context, const std::string& where,
                                                std::size_t& count) {
    const auto index = optionalInteger(attributes, name, context, where);
    if (!index) return std::nullopt;
    const std::string place = where + "." + name;
    auto values = reader.readFloats(*index, {components}, place);
    const std::size_t elements = values.size() / static_cast<std::size_t>(components);
    if (count != 0 && elements != count)
        context.fail(std::string(name) + " has " + std::to_string(elements) +
                         " instances, another attribute " + std::to_string(count),
                     place);
    count = elements;
    for (float v : values)
        if (!std::isfinite(v)) context.fail("instance value is not finite", place);
    return values;
}

} // namespace

void convertInstancing(const tinygltf::Model& model, std::vector<Node>& nodes, const AccessorReader& reader,
                       const LoadContext& context) {
    for (std::size_t n = 0; n < model.nodes.size() && n < nodes.size(); ++n) {
        const std::string where = at("nodes", n) + ".extensions.EXT_mesh_gpu_instancing";
        const auto* extension =
            findExtension(model.nodes[n].extensions, "EXT_mesh_gpu_instancing", context, at("nodes", n));
        if (!extension) continue;
        if (!extension->Has("attributes") || !extension->Get("attributes").IsObject())
            context.fail("the extension needs an attributes object", where);
        const tinygltf::Value& attributes = extension->Get("attributes");
        const std::string place = where + ".attributes";
        std::size_t count = 0;
        const auto translations = readAttribute(attributes, "TRANSLATION", 3, reader, context, place, count);
        const auto rotations = readAttribute(attributes, "ROTATION", 4, reader, context, place, count);
        const auto scales = readAttribute(attributes, "SCALE", 3, reader, context, place, count);
        if (count == 0) continue; // no TRS attribute: nothing to instance (the node draws once)
        if (model.nodes[n].mesh < 0) {
            context.warn("EXT_mesh_gpu_instancing on a node without a mesh: ignored", where);
            continue;
        }
        if (model.nodes[n].skin >= 0) {
            // A skinned vertex ignores the node's transforms (glTF 2.0 §3.7.3): instances would coincide.
            context.warn("EXT_mesh_gpu_instancing on a skinned node: drawn once, with its skin", where);
            continue;
        }
        Node& node = nodes[n];
        node.instances.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
            const glm::dvec3 t = translations ? glm::dvec3((*translations)[i * 3], (*translations)[i * 3 + 1],
                                                           (*translations)[i * 3 + 2])
                                              : glm::dvec3(0.0);
            // (x, y, z, w) as in node.rotation; math::composeTrs normalizes it.
            const glm::dquat r = rotations ? glm::dquat((*rotations)[i * 4 + 3], (*rotations)[i * 4],
                                                        (*rotations)[i * 4 + 1], (*rotations)[i * 4 + 2])
                                           : glm::dquat(1.0, 0.0, 0.0, 0.0);
            const glm::dvec3 s =
                scales ? glm::dvec3((*scales)[i * 3], (*scales)[i * 3 + 1], (*scales)[i * 3 + 2])
                       : glm::dvec3(1.0);
            node.instances.push_back(math::composeTrs(t, r, s));
        }
    }
}

} // namespace nacre::scene::gltf
