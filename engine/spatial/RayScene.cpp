#include "spatial/RayScene.h"

#include <cmath>

namespace nacre::spatial {

ObjectRay toObjectSpace(const Ray& ray, const glm::dmat4& objectFromWorld) {
    return {glm::vec3(objectFromWorld * glm::dvec4(ray.origin, 1.0)),
            glm::vec3(glm::dmat3(objectFromWorld) * ray.direction)};
}

RayScene::RayScene(const ObjectBvh& objects, std::span<const RayInstance> instances,
                   std::span<const TriangleBvh> shapes)
    : objects_(&objects), instances_(instances.begin(), instances.end()), shapes_(shapes) {
    objectFromWorld_.reserve(instances_.size());
    for (const RayInstance& instance : instances_) objectFromWorld_.push_back(glm::inverse(instance.world));
}

bool RayScene::intersectInstance(const Ray& ray, std::uint32_t object, double tMax, RayHit& best,
                                 bool bruteForce) const {
    const RayInstance& instance = instances_.at(object);
    const TriangleBvh& shape = shapes_[instance.shape];
    const ObjectRay local = toObjectSpace(ray, objectFromWorld_[object]);
    const float tMin = static_cast<float>(ray.tMin);
    const float limit = static_cast<float>(tMax);
    const TriangleHit hit =
        bruteForce ? shape.intersectBruteForce(local.origin, local.direction, tMin, limit, instance.culling)
                   : shape.intersect(local.origin, local.direction, tMin, limit, instance.culling);
    if (!hit) return false;
    const double t = hit.intersection.t;
    if (best && (t > best.distance || (t == best.distance && object > best.object))) return false;
    best.object = object;
    best.triangle = hit.triangle;
    best.barycentric = hit.intersection.barycentric;
    best.distance = t;
    best.frontFace = hit.intersection.frontFace;
    return true;
}

RayHit RayScene::intersect(const Ray& ray) const {
    RayHit best;
    objects_->traverseRay(ray, [&](std::uint32_t object, double tMax) {
        intersectInstance(ray, object, tMax, best, false);
        return best ? best.distance : tMax;
    });
    return best;
}

RayHit RayScene::intersectBruteForce(const Ray& ray) const {
    RayHit best;
    for (std::uint32_t object = 0; object < instances_.size(); ++object)
        intersectInstance(ray, object, best ? best.distance : ray.tMax, best, true);
    return best;
}

} // namespace nacre::spatial
