#include "scene/Scene.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace nacre::scene {
namespace {

// Conservative world bounds of the primitive as the instance poses it (Scene.h: posedBounds).
void growBounds(FlatScene& flat, const MeshInstance& instance, const Primitive& primitive,
                const Scene& scene) {
    std::vector<JointBox> jointBoxes;
    if (instance.skin >= 0 && !primitive.influences.empty())
        jointBoxes = jointBindBoxes(primitive, scene.skins[static_cast<std::size_t>(instance.skin)]);
    glm::dvec3 lo, hi;
    posedBounds(primitive, instance, jointBoxes, lo, hi);
    flat.boundsMin = glm::min(flat.boundsMin, lo);
    flat.boundsMax = glm::max(flat.boundsMax, hi);
}

// Every node's world transform, over the whole forest (a skin's joints need not be under the scene's
// roots the traversal visits).
std::vector<glm::dmat4> allNodeWorlds(const Scene& scene) {
    std::vector<glm::dmat4> world(scene.nodes.size(), glm::dmat4(1.0));
    std::vector<int> parent(scene.nodes.size(), -1);
    for (std::size_t n = 0; n < scene.nodes.size(); ++n)
        for (const int child : scene.nodes[n].children)
            if (child >= 0 && static_cast<std::size_t>(child) < scene.nodes.size())
                parent[static_cast<std::size_t>(child)] = static_cast<int>(n);
    std::vector<char> done(scene.nodes.size(), 0);
    std::vector<int> chain;
    for (std::size_t start = 0; start < scene.nodes.size(); ++start) {
        chain.clear();
        for (int n = static_cast<int>(start); n >= 0 && !done[static_cast<std::size_t>(n)];
             n = parent[static_cast<std::size_t>(n)]) {
            chain.push_back(n);
            if (chain.size() > scene.nodes.size())
                throw std::invalid_argument("flatten: node cycle through node " + std::to_string(start));
        }
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const auto n = static_cast<std::size_t>(*it);
            const int p = parent[n];
            world[n] = (p >= 0 ? world[static_cast<std::size_t>(p)] : glm::dmat4(1.0)) * scene.nodes[n].local;
            done[n] = 1;
        }
    }
    return world;
}

class Flattener {
  public:
    Flattener(const Scene& scene, FlatScene& flat)
        : scene_(scene), flat_(flat), onPath_(scene.nodes.size(), false) {}

    void visit(int nodeIndex, const glm::dmat4& parentWorld) {
        // The loader rejects bad hierarchies, but a Scene can also be built by hand: stay safe.
        if (nodeIndex < 0 || static_cast<std::size_t>(nodeIndex) >= scene_.nodes.size())
            throw std::out_of_range("flatten: node index " + std::to_string(nodeIndex) + " out of range (" +
                                    std::to_string(scene_.nodes.size()) + " nodes)");
        const auto n = static_cast<std::size_t>(nodeIndex);
        if (onPath_[n])
            throw std::invalid_argument("flatten: node cycle through node " + std::to_string(nodeIndex));
        const Node& node = scene_.nodes[n];
        const glm::dmat4 world = parentWorld * node.local;
        if (node.mesh >= 0) {
            if (static_cast<std::size_t>(node.mesh) >= scene_.meshes.size())
                throw std::out_of_range("flatten: node " + std::to_string(nodeIndex) + " has mesh index " +
                                        std::to_string(node.mesh) + " out of range");
            MeshInstance instance;
            instance.node = nodeIndex;
            instance.mesh = node.mesh;
            instance.world = world;
            const Mesh& mesh = scene_.meshes[static_cast<std::size_t>(node.mesh)];
            instance.morphWeights = node.weights.empty() ? mesh.weights : node.weights;
            if (node.skin >= 0) {
                if (static_cast<std::size_t>(node.skin) >= scene_.skins.size())
                    throw std::out_of_range("flatten: node " + std::to_string(nodeIndex) +
                                            " has skin index " + std::to_string(node.skin) + " out of range");
                instance.skin = node.skin;
                const Skin& skin = scene_.skins[static_cast<std::size_t>(node.skin)];
                const std::vector<glm::dmat4>& worlds = nodeWorlds();
                instance.skinMatrices.reserve(skin.joints.size());
                for (std::size_t j = 0; j < skin.joints.size(); ++j)
                    instance.skinMatrices.push_back(worlds.at(static_cast<std::size_t>(skin.joints[j])) *
                                                    skin.inverseBindMatrices.at(j));
            }
            if (node.instances.empty() || instance.skin >= 0) {
                for (const Primitive& primitive : mesh.primitives)
                    if (!primitive.positions.empty()) growBounds(flat_, instance, primitive, scene_);
                flat_.meshes.push_back(std::move(instance));
            } else {
                // EXT_mesh_gpu_instancing: one instance each, world = the node's world * its matrix.
                for (std::size_t i = 0; i < node.instances.size(); ++i) {
                    MeshInstance copy = instance;
                    copy.world = world * node.instances[i];
                    copy.instance = static_cast<int>(i);
                    for (const Primitive& primitive : mesh.primitives)
                        if (!primitive.positions.empty()) growBounds(flat_, copy, primitive, scene_);
                    flat_.meshes.push_back(std::move(copy));
                }
            }
        }
        if (node.camera >= 0) flat_.cameras.push_back({nodeIndex, node.camera, world});
        if (node.light >= 0) flat_.lights.push_back({nodeIndex, node.light, world});
        onPath_[n] = true;
        for (const int child : node.children) visit(child, world);
        onPath_[n] = false;
    }

  private:
    const std::vector<glm::dmat4>& nodeWorlds() {
        if (nodeWorlds_.empty()) nodeWorlds_ = allNodeWorlds(scene_);
        return nodeWorlds_;
    }

    const Scene& scene_;
    FlatScene& flat_;
    std::vector<bool> onPath_;
    std::vector<glm::dmat4> nodeWorlds_; // filled on the first skin
};

} // namespace

FlatScene flatten(const Scene& scene, int sceneIndex) {
    if (sceneIndex < 0 || static_cast<std::size_t>(sceneIndex) >= scene.scenes.size())
        throw std::out_of_range("flatten: scene index " + std::to_string(sceneIndex) + " out of range: " +
                                (scene.sourcePath.empty() ? std::string("the scene") : scene.sourcePath) +
                                " has " + std::to_string(scene.scenes.size()) + " scene(s)");
    FlatScene flat;
    flat.sceneIndex = sceneIndex;
    // Empty until a mesh grows them: min > max tells "no geometry" (Scene.h).
    flat.boundsMin = glm::dvec3(std::numeric_limits<double>::max());
    flat.boundsMax = glm::dvec3(std::numeric_limits<double>::lowest());
    Flattener flattener(scene, flat);
    for (const int root : scene.scenes[static_cast<std::size_t>(sceneIndex)].nodes)
        flattener.visit(root, glm::dmat4(1.0));
    return flat;
}

} // namespace nacre::scene
