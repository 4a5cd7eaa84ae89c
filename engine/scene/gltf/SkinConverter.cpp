#include "SkinConverter.h"

#include <cmath>

namespace nacre::scene::gltf {

std::vector<Skin> convertSkins(const tinygltf::Model& model, const AccessorReader& reader,
                               const LoadContext& context) {
    std::vector<Skin> skins;
    for (std::size_t s = 0; s < model.skins.size(); ++s) {
        const tinygltf::Skin& source = model.skins[s];
        const std::string where = at("skins", s);
        Skin skin;
        skin.name = source.name;
        if (source.joints.empty()) context.fail("a skin needs at least one joint", where + ".joints");
        for (std::size_t j = 0; j < source.joints.size(); ++j) {
            const int joint = source.joints[j];
            if (joint < 0 || static_cast<std::size_t>(joint) >= model.nodes.size())
                context.fail("node index " + std::to_string(joint) + " out of range (" +
                                 std::to_string(model.nodes.size()) + " nodes)",
                             where + "." + at("joints", j));
        }
        skin.joints = source.joints;
        if (source.skeleton >= 0 && static_cast<std::size_t>(source.skeleton) >= model.nodes.size())
            context.fail("skeleton node index out of range", where + ".skeleton");
        skin.skeleton = source.skeleton;
        // §3.7.3.1: without inverseBindMatrices each is the identity (the joints are in bind pose).
        skin.inverseBindMatrices.assign(skin.joints.size(), glm::dmat4(1.0));
        if (source.inverseBindMatrices >= 0) {
            const std::string place = where + ".inverseBindMatrices";
            const auto values = reader.readMatrices4(source.inverseBindMatrices, place);
            if (values.size() / 16 < skin.joints.size())
                context.fail(std::to_string(values.size() / 16) + " inverse bind matrices for " +
                                 std::to_string(skin.joints.size()) + " joints",
                             place);
            for (std::size_t j = 0; j < skin.joints.size(); ++j)
                for (int column = 0; column < 4; ++column)
                    for (int row = 0; row < 4; ++row) {
                        const float value = values[j * 16 + static_cast<std::size_t>(column * 4 + row)];
                        if (!std::isfinite(value))
                            context.fail("inverse bind matrix " + std::to_string(j) + " is not finite",
                                         place);
                        skin.inverseBindMatrices[j][column][row] = value;
                    }
        }
        skins.push_back(std::move(skin));
    }
    return skins;
}

void checkSkinnedMeshes(Scene& scene, const LoadContext& context) {
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
        Node& node = scene.nodes[n];
        if (node.mesh < 0) continue;
        Mesh& mesh = scene.meshes[static_cast<std::size_t>(node.mesh)];
        const std::size_t targets = mesh.weights.size();
        if (!node.weights.empty() && node.weights.size() != targets) {
            context.warn("node has " + std::to_string(node.weights.size()) + " morph weights but its mesh " +
                             std::to_string(targets) + " targets: the mesh's weights used",
                         at("nodes", n) + ".weights");
            node.weights.clear();
        }
        if (node.skin < 0) continue;
        const std::size_t joints = scene.skins[static_cast<std::size_t>(node.skin)].joints.size();
        bool anySkinned = false;
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            Primitive& primitive = mesh.primitives[p];
            anySkinned = anySkinned || !primitive.influences.empty();
            for (std::size_t set = 0; set < primitive.influences.size(); ++set) {
                SkinInfluences& influences = primitive.influences[set];
                for (std::size_t v = 0; v < influences.joints.size(); ++v)
                    for (int i = 0; i < 4; ++i) {
                        if (influences.joints[v][i] < joints) continue;
                        if (influences.weights[v][i] != 0.0f)
                            context.fail(
                                "JOINTS_" + std::to_string(set) + " value " +
                                    std::to_string(influences.joints[v][i]) + " at vertex " +
                                    std::to_string(v) + " is not a joint of skin " +
                                    std::to_string(node.skin) + " (" + std::to_string(joints) + " joints)",
                                at("meshes", static_cast<std::size_t>(node.mesh)) + "." +
                                    at("primitives", p) + ".attributes.JOINTS_" + std::to_string(set));
                        influences.joints[v][i] = 0;
                    }
            }
        }
        if (!anySkinned)
            context.warn("the node has a skin but its mesh no JOINTS_0 and WEIGHTS_0: drawn unskinned",
                         at("nodes", n) + ".skin");
    }
}

} // namespace nacre::scene::gltf
