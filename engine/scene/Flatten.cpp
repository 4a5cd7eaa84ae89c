#include "scene/Scene.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace nacre::scene {
namespace {

// Conservative world bounds of an object-space box: the 8 transformed corners.
void growBounds(FlatScene& flat, const glm::dmat4& world, const Primitive& primitive) {
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 local((corner & 1) ? primitive.boundsMax.x : primitive.boundsMin.x,
                               (corner & 2) ? primitive.boundsMax.y : primitive.boundsMin.y,
                               (corner & 4) ? primitive.boundsMax.z : primitive.boundsMin.z);
        const glm::dvec3 p = glm::dvec3(world * glm::dvec4(local, 1.0));
        flat.boundsMin = glm::min(flat.boundsMin, p);
        flat.boundsMax = glm::max(flat.boundsMax, p);
    }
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
            flat_.meshes.push_back({nodeIndex, node.mesh, world});
            for (const Primitive& primitive : scene_.meshes[static_cast<std::size_t>(node.mesh)].primitives)
                if (!primitive.positions.empty()) growBounds(flat_, world, primitive);
        }
        if (node.camera >= 0) flat_.cameras.push_back({nodeIndex, node.camera, world});
        if (node.light >= 0) flat_.lights.push_back({nodeIndex, node.light, world});
        onPath_[n] = true;
        for (const int child : node.children) visit(child, world);
        onPath_[n] = false;
    }

  private:
    const Scene& scene_;
    FlatScene& flat_;
    std::vector<bool> onPath_;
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
