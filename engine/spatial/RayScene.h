#pragma once
// Ray queries over a scene: the object BVH finds the instances a ray may meet, each instance brings
// the ray into object space and asks its primitive's triangle BVH (shared by every instance of that
// primitive) for the nearest hit.

#include "spatial/ObjectBvh.h"
#include "spatial/TriangleBvh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace nacre::spatial {

struct RayInstance {
    glm::dmat4 world{1.0};                        // object -> world
    std::uint32_t shape = 0;                      // index of its triangle BVH
    FaceCulling culling = FaceCulling::BackFaces; // BackFaces for single-sided materials
};

struct RayHit {
    static constexpr std::uint32_t NONE = 0xffffffffu;
    std::uint32_t object = NONE; // instance (object BVH item) index
    std::uint32_t triangle = 0;  // in the instance's primitive
    glm::vec3 barycentric{0.0f}; // weights of the triangle's vertices 0, 1, 2
    double distance = 0.0;       // t along the world ray (a distance: the direction is a unit vector)
    bool frontFace = true;       // in object space: the side the glTF winding calls front
    explicit operator bool() const { return object != NONE; }
};

// The object-space ray of an instance: the world ray through the inverse of its matrix, in double,
// then cast. Not normalized, so that t stays the world distance.
struct ObjectRay {
    glm::vec3 origin;
    glm::vec3 direction;
};
ObjectRay toObjectSpace(const Ray& ray, const glm::dmat4& objectFromWorld);

class RayScene {
  public:
    // `objects` is the BVH over the instances' world boxes (item i = instances[i]); both it and
    // `shapes` must outlive this.
    RayScene(const ObjectBvh& objects, std::span<const RayInstance> instances,
             std::span<const TriangleBvh> shapes);

    // Nearest hit within [ray.tMin, ray.tMax]; equal distances: the lowest (object, triangle).
    RayHit intersect(const Ray& ray) const;
    // The same, testing every triangle of every instance (the reference the tests compare with).
    RayHit intersectBruteForce(const Ray& ray) const;

  private:
    bool intersectInstance(const Ray& ray, std::uint32_t object, double tMax, RayHit& best,
                           bool bruteForce) const;

    const ObjectBvh* objects_;
    std::vector<RayInstance> instances_;
    std::vector<glm::dmat4> objectFromWorld_;
    std::span<const TriangleBvh> shapes_;
};

} // namespace nacre::spatial
