// Ray queries through the BVHs against brute force (every triangle of every instance): the same
// nearest hit (object, triangle, weights, distance), including rays through edges and vertices of a
// mesh, rays along an edge, and rays parallel to the triangles.

#include "SpatialTestSupport.h"
#include "spatial/RayScene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace nacre::spatial {
namespace {

using namespace testing;

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};

// An n x n grid of unit quads in z = 0, two CCW triangles each (split along alternating diagonals),
// integer vertex coordinates: rays can pass exactly through vertices and edges.
Mesh grid(int n) {
    Mesh mesh;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) mesh.positions.push_back(glm::vec3(x, y, 0));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const auto a = static_cast<std::uint32_t>(y * (n + 1) + x), b = a + 1,
                       c = a + static_cast<std::uint32_t>(n) + 1, d = c + 1;
            if ((x + y) % 2)
                mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
            else
                mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});
        }
    return mesh;
}

Mesh triangleSoup(Rng& rng, int count, double extent, double size) {
    Mesh mesh;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 c = uniformPoint(rng, glm::dvec3(-extent), glm::dvec3(extent));
        for (int k = 0; k < 3; ++k)
            mesh.positions.push_back(glm::vec3(c + uniformPoint(rng, glm::dvec3(-size), glm::dvec3(size))));
    }
    return mesh; // non-indexed
}

Mesh sphere(int segments, int rings) {
    Mesh mesh;
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const double theta = M_PI * r / rings, phi = 2.0 * M_PI * s / segments;
            mesh.positions.push_back(glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                               -std::sin(theta) * std::sin(phi)));
        }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const auto a = static_cast<std::uint32_t>(r * (segments + 1) + s),
                       b = a + static_cast<std::uint32_t>(segments) + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    return mesh;
}

void expectSameHit(const TriangleHit& actual, const TriangleHit& expected, const std::string& what) {
    ASSERT_EQ(static_cast<bool>(actual), static_cast<bool>(expected)) << what;
    if (!expected) return;
    EXPECT_EQ(actual.triangle, expected.triangle) << what;
    EXPECT_EQ(actual.intersection.t, expected.intersection.t) << what;
    EXPECT_EQ(actual.intersection.barycentric, expected.intersection.barycentric) << what;
}

TEST(RayTest, TriangleBvhMatchesBruteForceOnRandomRays) {
    Rng rng(5);
    const std::vector<Mesh> meshes = {triangleSoup(rng, 3000, 5.0, 0.6), sphere(64, 32), grid(16)};
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const TriangleBvh bvh(meshes[m].positions, meshes[m].indices);
        int hits = 0;
        for (int i = 0; i < 2000; ++i) {
            const glm::vec3 o(uniformPoint(rng, glm::dvec3(-8.0), glm::dvec3(8.0)));
            const glm::vec3 target(uniformPoint(rng, glm::dvec3(-3.0), glm::dvec3(3.0)) +
                                   (m == 2 ? glm::dvec3(8.0, 8.0, 0.0) : glm::dvec3(0.0)));
            const glm::vec3 w = glm::normalize(target - o);
            for (FaceCulling culling : {FaceCulling::BackFaces, FaceCulling::None}) {
                const TriangleHit expected = bvh.intersectBruteForce(o, w, 0.0f, INFINITY, culling);
                expectSameHit(bvh.intersect(o, w, 0.0f, INFINITY, culling), expected,
                              "mesh " + std::to_string(m) + " ray " + std::to_string(i));
                hits += expected ? 1 : 0;
            }
            if (HasFailure()) return;
        }
        EXPECT_GT(hits, 300) << "mesh " << m;
    }
}

TEST(RayTest, RaysThroughVerticesAndEdgesOfAMeshHitIt) {
    const Mesh mesh = grid(8);
    const TriangleBvh bvh(mesh.positions, mesh.indices);
    int count = 0;
    // Straight down and tilted, through every inner vertex, edge midpoint and diagonal midpoint (on the
    // mesh's border a ray may rightly fall off by rounding).
    for (const glm::vec3 tilt :
         {glm::vec3(0.0f), glm::vec3(0.25f, 0.5f, 0.0f), glm::vec3(-0.75f, 0.125f, 0.0f)}) {
        for (int y2 = 1; y2 < 16; ++y2)
            for (int x2 = 1; x2 < 16; ++x2) {
                const glm::vec3 target(0.5f * x2, 0.5f * y2, 0.0f);
                const glm::vec3 w = glm::normalize(glm::vec3(0.0f, 0.0f, -1.0f) - tilt);
                const glm::vec3 o = target - 4.0f * w;
                const std::string what =
                    "through (" + std::to_string(target.x) + ", " + std::to_string(target.y) + ")";
                const TriangleHit expected =
                    bvh.intersectBruteForce(o, w, 0.0f, INFINITY, FaceCulling::BackFaces);
                EXPECT_TRUE(expected) << what << ": the ray slipped between triangles";
                expectSameHit(bvh.intersect(o, w, 0.0f, INFINITY, FaceCulling::BackFaces), expected, what);
                if (expected) {
                    EXPECT_NEAR(expected.intersection.t, 4.0f, 1e-5f) << what;
                }
                ++count;
            }
    }
    EXPECT_EQ(count, 3 * 15 * 15);
}

TEST(RayTest, RaysAlongEdgesAndParallelToTheMeshMissIt) {
    const Mesh mesh = grid(8);
    const TriangleBvh bvh(mesh.positions, mesh.indices);
    for (int k = 0; k <= 8; ++k) {
        // Along the grid lines (each an edge of several triangles), along a diagonal edge, and above.
        const std::pair<glm::vec3, glm::vec3> rays[] = {
            {glm::vec3(-1.0f, k, 0.0f), glm::vec3(1.0f, 0.0f, 0.0f)},
            {glm::vec3(k, -1.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f)},
            {glm::vec3(-1.0f, -1.0f, 0.0f), glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f))},
            {glm::vec3(-1.0f, k, 0.5f), glm::vec3(1.0f, 0.0f, 0.0f)},
        };
        for (const auto& [o, w] : rays) {
            EXPECT_FALSE(bvh.intersectBruteForce(o, w, 0.0f, INFINITY, FaceCulling::None));
            EXPECT_FALSE(bvh.intersect(o, w, 0.0f, INFINITY, FaceCulling::None));
        }
    }
}

// World boxes of an instance as GpuScene computes them: the eight corners of the object box.
BoxD worldBox(const Mesh& mesh, const glm::dmat4& world) {
    math::Aabb local;
    for (const glm::vec3& p : mesh.positions) local.expand(p);
    BoxD box;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 c((corner & 1) ? local.max.x : local.min.x, (corner & 2) ? local.max.y : local.min.y,
                           (corner & 4) ? local.max.z : local.min.z);
        const glm::dvec3 w(world * glm::dvec4(c, 1.0));
        box.min = glm::min(box.min, w);
        box.max = glm::max(box.max, w);
    }
    return box;
}

void compareScene(const glm::dvec3& offset, std::uint64_t seed) {
    Rng rng(seed);
    const std::vector<Mesh> meshes = {sphere(24, 12), grid(6), triangleSoup(rng, 200, 1.0, 0.3)};
    std::vector<TriangleBvh> shapes;
    for (const Mesh& mesh : meshes) shapes.emplace_back(mesh.positions, mesh.indices);
    std::vector<RayInstance> instances;
    std::vector<BoxD> boxes;
    for (int i = 0; i < 300; ++i) {
        RayInstance instance;
        instance.shape = static_cast<std::uint32_t>(i % 3);
        glm::dmat4 world =
            glm::translate(glm::dmat4(1.0), offset + uniformPoint(rng, glm::dvec3(-20.0), glm::dvec3(20.0)));
        world = world * glm::dmat4(randomRotation(rng));
        glm::dvec3 scale = uniformPoint(rng, glm::dvec3(0.2), glm::dvec3(2.0));
        if (i % 5 == 0) scale.x = -scale.x; // mirrored
        world = glm::scale(world, scale);
        instance.world = world;
        instance.culling = i % 2 ? FaceCulling::BackFaces : FaceCulling::None;
        instances.push_back(instance);
        boxes.push_back(worldBox(meshes[instance.shape], world));
    }
    const ObjectBvh objects(boxes);
    const RayScene scene(objects, instances, shapes);
    int hits = 0;
    for (int r = 0; r < 1500; ++r) {
        Ray ray;
        ray.origin = offset + uniformPoint(rng, glm::dvec3(-30.0), glm::dvec3(30.0));
        const glm::dvec3 target = 0.5 * (boxes[static_cast<std::size_t>(r) % boxes.size()].min +
                                         boxes[static_cast<std::size_t>(r) % boxes.size()].max);
        ray.direction =
            glm::normalize(target + uniformPoint(rng, glm::dvec3(-0.5), glm::dvec3(0.5)) - ray.origin);
        if (r % 7 == 0) ray.tMin = 2.0;
        const RayHit expected = scene.intersectBruteForce(ray);
        const RayHit actual = scene.intersect(ray);
        ASSERT_EQ(static_cast<bool>(actual), static_cast<bool>(expected)) << "ray " << r;
        if (!expected) continue;
        ++hits;
        EXPECT_EQ(actual.object, expected.object) << "ray " << r;
        EXPECT_EQ(actual.triangle, expected.triangle) << "ray " << r;
        EXPECT_EQ(actual.distance, expected.distance) << "ray " << r;
        EXPECT_EQ(actual.barycentric, expected.barycentric) << "ray " << r;
        EXPECT_GE(actual.distance, ray.tMin);
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(hits, 700);
}

TEST(RayTest, SceneQueryMatchesBruteForce) {
    compareScene(glm::dvec3(0.0), 21);
}
TEST(RayTest, SceneQueryMatchesBruteForceFarFromTheOrigin) {
    compareScene(glm::dvec3(1e7, 2e7, -1e7), 22);
}

TEST(RayTest, HitPointLiesOnTheRay) {
    const Mesh mesh = sphere(32, 16);
    const std::vector<TriangleBvh> shapes = {TriangleBvh(mesh.positions, mesh.indices)};
    const glm::dmat4 world =
        glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(3.0, 0.0, 0.0)), glm::dvec3(-2.0, 2.0, 2.0));
    const std::vector<RayInstance> instances = {{world, 0, FaceCulling::BackFaces}};
    const std::vector<BoxD> boxes = {worldBox(mesh, world)};
    const ObjectBvh objects(boxes);
    const RayScene scene(objects, instances, shapes);
    Ray ray;
    ray.origin = glm::dvec3(3.0, 0.0, 10.0);
    ray.direction = glm::dvec3(0.0, 0.0, -1.0);
    const RayHit hit = scene.intersect(ray);
    ASSERT_TRUE(hit);
    EXPECT_TRUE(hit.frontFace) << "a mirrored instance keeps its front faces outward";
    EXPECT_NEAR(hit.distance, 8.0, 0.02); // the tessellated sphere of radius 2 is a little inside it
    // Nothing when the sphere is behind the ray's range.
    ray.tMax = 7.0;
    EXPECT_FALSE(scene.intersect(ray));
    // No object at all.
    const ObjectBvh none(std::vector<BoxD>{});
    EXPECT_FALSE(RayScene(none, {}, shapes).intersect(ray));
}

} // namespace
} // namespace nacre::spatial
