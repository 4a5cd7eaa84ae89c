#include "common/RotatedSquare.h"

#include "math/PolygonCoverage.h"

namespace nacre::app {

std::vector<glm::dvec2> rotatedSquareInImage(const LoadedScene& square, const render::CameraView& view,
                                             int width, int height) {
    const scene::MeshInstance& instance = square.flat.meshes.at(0);
    const scene::Primitive& primitive =
        square.scene.meshes.at(static_cast<std::size_t>(instance.mesh)).primitives.at(0);
    std::vector<glm::dvec2> corners;
    for (const glm::vec3& p : primitive.positions) {
        const glm::dvec3 world = glm::dvec3(instance.world * glm::dvec4(glm::dvec3(p), 1.0));
        corners.push_back(math::clipToImage(
            glm::dmat4(view.viewProjection()) * glm::dvec4(world - view.eye, 1.0), width, height));
    }
    return corners;
}

} // namespace nacre::app
