#include "support/Shapes.h"

#include <cmath>

namespace nacre::test {

scene::Primitive uvSphere(float radius, int segments, int rings) {
    scene::Primitive sphere;
    sphere.texCoords.emplace_back();
    const double pi = 3.14159265358979323846;
    for (int ring = 0; ring <= rings; ++ring) {
        const double theta = pi * ring / rings; // from +Y down to -Y
        for (int segment = 0; segment <= segments; ++segment) {
            const double phi = 2.0 * pi * segment / segments;
            const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta),
                               std::sin(theta) * std::cos(phi));
            sphere.positions.push_back(glm::vec3(n * static_cast<double>(radius)));
            sphere.normals.push_back(glm::vec3(n));
            sphere.texCoords[0].push_back(
                glm::vec2(static_cast<float>(segment) / static_cast<float>(segments),
                          static_cast<float>(ring) / static_cast<float>(rings)));
        }
    }
    const auto index = [&](int ring, int segment) {
        return static_cast<std::uint32_t>(ring * (segments + 1) + segment);
    };
    for (int ring = 0; ring < rings; ++ring) {
        for (int segment = 0; segment < segments; ++segment) {
            // Counter-clockwise seen from outside.
            sphere.indices.insert(sphere.indices.end(), {index(ring, segment), index(ring + 1, segment),
                                                         index(ring + 1, segment + 1)});
            sphere.indices.insert(sphere.indices.end(), {index(ring, segment), index(ring + 1, segment + 1),
                                                         index(ring, segment + 1)});
        }
    }
    sphere.boundsMin = glm::vec3(-radius);
    sphere.boundsMax = glm::vec3(radius);
    return sphere;
}

scene::Scene singleObjectScene(scene::Primitive primitive, const scene::Material& material, float ymag) {
    scene::Scene scene;
    primitive.material = 0;
    scene.materials.push_back(material);
    scene.meshes.push_back({"object", {std::move(primitive)}, {}});
    scene::Camera camera;
    camera.type = scene::Camera::Type::Orthographic;
    camera.xmag = camera.ymag = ymag;
    camera.znear = 0.1f;
    camera.zfar = 20.0f;
    scene.cameras.push_back(camera);
    scene::Node object;
    object.name = "object";
    object.mesh = 0;
    scene::Node eye;
    eye.name = "camera";
    eye.camera = 0;
    eye.local = glm::dmat4(1.0);
    eye.local[3] = glm::dvec4(0.0, 0.0, 5.0, 1.0);
    scene.nodes = {object, eye};
    scene.scenes.push_back({"scene", {0, 1}});
    return scene;
}

void addLight(scene::Scene& scene, const scene::Light& light, const glm::dmat4& world) {
    scene.lights.push_back(light);
    scene::Node node;
    node.name = "light";
    node.light = static_cast<int>(scene.lights.size() - 1);
    node.local = world;
    scene.nodes.push_back(node);
    scene.scenes[0].nodes.push_back(static_cast<int>(scene.nodes.size() - 1));
}

} // namespace nacre::test
