// Loop and linear subdivision (geometry/Subdivision.h): counts, closedness, seams, boundary rules,
// convergence to the limit surface, degenerate input.
#include "geometry/Subdivision.h"

#include "MeshTestSupport.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

using geometry::subdivide;
using geometry::SubdivisionScheme;

TEST(Subdivision, FaceAndVertexCountsPerLevelOnAClosedMesh) {
    // Octahedron: V 6, E 12, F 8. Each level: V' = V + E, E' = 2E + 3F, F' = 4F (Euler stays 2).
    std::size_t V = 6, E = 12, F = 8;
    for (int level = 0; level <= 4; ++level) {
        for (auto scheme : {SubdivisionScheme::Loop, SubdivisionScheme::Linear}) {
            const auto result = subdivide(octahedron(), scheme, level);
            EXPECT_EQ(result.primitive.triangleCount(), 8u << (2 * level)) << "F * 4^n, level " << level;
            EXPECT_EQ(result.welded.positions.size(), V);
            const Topology topology = topologyOf(result.primitive);
            EXPECT_EQ(topology.vertices, V);
            EXPECT_EQ(topology.edges, E);
            EXPECT_TRUE(topology.closed()) << "level " << level;
            EXPECT_EQ(static_cast<long>(V) - static_cast<long>(E) + static_cast<long>(F), 2);
        }
        V += E;
        const std::size_t nextE = 2 * E + 3 * F;
        E = nextE;
        F *= 4;
    }
}

TEST(Subdivision, FaceAndVertexCountsPerLevelOnAnOpenMesh) {
    // 4x4 grid: V 25, F 32, 16 boundary edges; the boundary doubles each level, Euler stays 1.
    for (int level = 0; level <= 4; ++level) {
        const auto result = subdivide(gridPlane(4), SubdivisionScheme::Loop, level);
        const std::size_t side = (4u << level) + 1;
        EXPECT_EQ(result.primitive.triangleCount(), 32u << (2 * level));
        EXPECT_EQ(result.primitive.vertexCount(), side * side);
        const Topology topology = topologyOf(result.primitive);
        EXPECT_EQ(topology.boundaryEdges, 16u << level);
        EXPECT_EQ(topology.nonManifoldEdges, 0u);
        EXPECT_TRUE(topology.consistentlyOriented);
        EXPECT_EQ(static_cast<long>(topology.vertices) - static_cast<long>(topology.edges) +
                      static_cast<long>(result.primitive.triangleCount()),
                  1);
    }
}

TEST(Subdivision, SeamsAreWeldedForTheTopologyAndKeptInUv) {
    const scene::Primitive cube = splitCube(); // 24 vertices, 8 positions
    for (int level = 1; level <= 3; ++level) {
        const auto result = subdivide(cube, SubdivisionScheme::Loop, level);
        const Topology topology = topologyOf(result.primitive);
        EXPECT_TRUE(topology.closed()) << "level " << level;
        EXPECT_EQ(result.primitive.triangleCount(), 12u << (2 * level));
        // Welded: 8 + 18 + 12 = 26 positions after one level (V + E), as the 8-vertex cube.
        if (level == 1) {
            EXPECT_EQ(topology.vertices, 26u);
        }
        // Seams stay seams: more vertices than positions, and vertices sharing a position differ in UV.
        EXPECT_GT(result.primitive.vertexCount(), topology.vertices);
        std::map<std::uint32_t, std::vector<glm::vec2>> uvsAt;
        for (std::size_t a = 0; a < result.primitive.vertexCount(); ++a) {
            const std::uint32_t g = result.welded.weldOf[a];
            EXPECT_EQ(result.primitive.positions[a], glm::vec3(result.welded.positions[g]));
            uvsAt[g].push_back(result.primitive.texCoords[0][a]);
        }
        std::size_t splitPositions = 0, distinctUvPositions = 0;
        for (const auto& [g, uvs] : uvsAt) {
            if (uvs.size() > 1) ++splitPositions;
            if (std::any_of(uvs.begin(), uvs.end(), [&](const glm::vec2& uv) { return uv != uvs.front(); }))
                ++distinctUvPositions;
        }
        const std::size_t edgePoints = 12u * ((1u << level) - 1u);
        EXPECT_EQ(splitPositions, 8u + edgePoints) << "the corners and the points along the 12 edges";
        // The cube's face mapping gives two of its corners the same UV on all three faces.
        EXPECT_EQ(distinctUvPositions, 6u + edgePoints);
        // Every UV stays inside its face's square: interpolated per corner, never across a seam.
        for (const glm::vec2& uv : result.primitive.texCoords[0]) {
            EXPECT_GE(uv.x, 0.0f);
            EXPECT_LE(uv.x, 1.0f);
            EXPECT_GE(uv.y, 0.0f);
            EXPECT_LE(uv.y, 1.0f);
        }
    }
}

TEST(Subdivision, LinearKeepsEveryOriginalVertexAndSplitsEdgesAtTheirMiddle) {
    scene::Primitive bumpy = seamSphere(1.0f, 12, 6);
    for (std::size_t v = 0; v < bumpy.positions.size(); ++v)
        bumpy.positions[v] *= 1.0f + 0.1f * static_cast<float>(v % 3); // not a sphere any more
    // Keep the seam welded: same factor on both copies of a seam position.
    const auto welded = geometry::weldByPosition(seamSphere(1.0f, 12, 6));
    std::vector<float> factor(welded.positions.size(), 0.0f);
    for (std::size_t v = 0; v < bumpy.positions.size(); ++v)
        if (factor[welded.weldOf[v]] == 0.0f)
            factor[welded.weldOf[v]] = 1.0f + 0.1f * static_cast<float>(v % 3);
    bumpy = seamSphere(1.0f, 12, 6);
    for (std::size_t v = 0; v < bumpy.positions.size(); ++v) bumpy.positions[v] *= factor[welded.weldOf[v]];

    const auto once = subdivide(bumpy, SubdivisionScheme::Linear, 1);
    const auto result = subdivide(bumpy, SubdivisionScheme::Linear, 3);
    for (std::size_t v = 0; v < bumpy.positions.size(); ++v) {
        EXPECT_EQ(result.primitive.positions[v], bumpy.positions[v]) << "vertex " << v << " moved";
        EXPECT_EQ(result.primitive.texCoords[0][v], bumpy.texCoords[0][v]);
    }
    // Each child's corner m_ab is the exact middle of its parent's a and b (computed in double).
    const auto& parent = bumpy.indices;
    const auto& child = once.primitive.indices;
    for (std::size_t f = 0; f < parent.size() / 3; ++f) {
        const glm::dvec3 a(bumpy.positions[parent[3 * f]]), b(bumpy.positions[parent[3 * f + 1]]);
        const glm::vec3 expected(0.5 * (a + b));
        EXPECT_EQ(once.primitive.positions[child[12 * f + 1]], expected);
    }
}

// The Loop limit position of a vertex of valence n (Loop 1987; Hoppe et al. 1994): the centre weighs
// 3/8 / (3/8 + n beta), each neighbour beta / (3/8 + n beta).
glm::dvec3 loopLimit(const glm::dvec3& centre, const glm::dvec3& neighbourSum, std::size_t n) {
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / static_cast<double>(n));
    const double beta = (5.0 / 8.0 - c * c) / static_cast<double>(n);
    return (3.0 / 8.0 * centre + beta * neighbourSum) / (3.0 / 8.0 + static_cast<double>(n) * beta);
}

TEST(Subdivision, LoopConvergesToItsLimitSurfaceAtTheStatedRate) {
    // Octahedron, all valence 4. The position of an original vertex after k levels is exactly
    // limit + mu^k (p0 - limit) with mu = (3/8 + cos(2 pi / 4) / 4)^2 = 9/64: the subdominant
    // eigenvalue of Loop's vertex mask restricted to the centre and its ring's mean. Bound tested:
    // |p_k - limit| <= (9/64)^k |p_0 - limit| (1 + 1e-9).
    const scene::Primitive mesh = octahedron();
    const glm::dvec3 p0(1, 0, 0);
    const glm::dvec3 limit = loopLimit(p0, glm::dvec3(0.0), 4); // the 4 neighbours of +X sum to 0
    EXPECT_NEAR(limit.x, 0.375 / (0.375 + 4 * (5.0 / 8.0 - 9.0 / 64.0) / 4), 1e-15);
    const double initial = glm::length(p0 - limit);
    double previousMesh = 0.0;
    for (int k = 1; k <= 6; ++k) {
        const auto result = subdivide(mesh, SubdivisionScheme::Loop, k);
        const double distance = glm::length(result.welded.positions[0] - limit);
        EXPECT_LE(distance, std::pow(9.0 / 64.0, k) * initial * (1 + 1e-9) + 1e-15) << "level " << k;
        EXPECT_GE(distance, std::pow(9.0 / 64.0, k) * initial * (1 - 1e-6)) << "the rate is exact, not loose";

        // Mesh-wide: every vertex's distance to its own limit point (the limit mask over its ring)
        // shrinks at least 4-fold per level once the new vertices are regular (valence 6: mu = 1/4).
        const auto& w = result.welded;
        std::vector<glm::dvec3> sums(w.positions.size(), glm::dvec3(0.0));
        std::vector<std::size_t> valence(w.positions.size(), 0);
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
        for (std::size_t f = 0; f < w.triangles.size() / 3; ++f)
            for (int c = 0; c < 3; ++c)
                edges[std::minmax(w.triangles[3 * f + c], w.triangles[3 * f + (c + 1) % 3])]++;
        for (const auto& [edge, count] : edges) {
            sums[edge.first] += w.positions[edge.second];
            sums[edge.second] += w.positions[edge.first];
            ++valence[edge.first];
            ++valence[edge.second];
        }
        double worst = 0.0;
        for (std::size_t v = 0; v < w.positions.size(); ++v)
            worst =
                std::max(worst, glm::length(w.positions[v] - loopLimit(w.positions[v], sums[v], valence[v])));
        if (k >= 2) {
            EXPECT_LE(worst, 0.25 * previousMesh * (1 + 1e-6)) << "level " << k;
        }
        previousMesh = worst;
    }
}

TEST(Subdivision, ABoundaryStaysABoundaryAndConvergesToItsCubicBSpline) {
    // A hexagonal fan: the boundary turns by 60 degrees at each vertex (under kCornerTurnDegrees: smoothed).
    scene::Primitive fan;
    fan.positions.push_back({0, 0, 0});
    for (int i = 0; i < 6; ++i) {
        const double a = 2.0 * std::numbers::pi * i / 6;
        fan.positions.push_back({static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)), 0});
    }
    for (std::uint32_t i = 0; i < 6; ++i) fan.indices.insert(fan.indices.end(), {0, 1 + i, 1 + (i + 1) % 6});
    for (int k = 1; k <= 6; ++k) {
        const auto result = subdivide(fan, SubdivisionScheme::Loop, k);
        const Topology topology = topologyOf(result.primitive);
        EXPECT_EQ(topology.boundaryEdges, 6u << k);
        // The original boundary vertex converges to the cubic B-spline's (b- + 4 b + b+) / 6 at rate 1/4.
        const glm::dvec3 b(fan.positions[1]), before(fan.positions[6]), after(fan.positions[2]);
        const glm::dvec3 limit = (before + 4.0 * b + after) / 6.0;
        EXPECT_LE(glm::length(result.welded.positions[1] - limit),
                  std::pow(0.25, k) * glm::length(b - limit) * (1 + 1e-9));
        for (const auto& p : result.primitive.positions) EXPECT_EQ(p.z, 0.0f);
    }
}

TEST(Subdivision, APlanarGridKeepsItsSquareAndItsParameterization) {
    // Corners (90-degree turns) stay; straight boundaries stay straight; Loop reproduces the regular
    // lattice, so positions still equal their texture coordinates.
    const auto result = subdivide(gridPlane(3), SubdivisionScheme::Loop, 3);
    for (std::size_t v = 0; v < result.primitive.vertexCount(); ++v) {
        const glm::vec3 p = result.primitive.positions[v];
        const glm::vec2 uv = result.primitive.texCoords[0][v];
        EXPECT_EQ(p.y, 0.0f);
        EXPECT_NEAR(p.x, uv.x, 1e-6f);
        EXPECT_NEAR(p.z, uv.y, 1e-6f);
    }
    EXPECT_EQ(result.primitive.boundsMin, glm::vec3(0, 0, 0));
    EXPECT_EQ(result.primitive.boundsMax, glm::vec3(1, 0, 1));
}

TEST(Subdivision, DegenerateInputIsHandledWithoutNaN) {
    scene::Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0},  {0, 1, 0}, {1, 1, 0}, // a quad
                   {2, 0, 0}, {3, 0, 0},  {4, 0, 0},            // collinear: zero area
                   {5, 5, 5},                                   // isolated
                   {0, 0, 1}, {0, 0, -1},                       // two fins on the quad's edge 0-1
                   {7, 7, 7}, {7, 7, 7},  {7, 7, 7}};           // three coincident points
    p.indices = {0,  1,  2,  2, 1, 3,                           // quad
                 4,  5,  6,                                     // zero area, distinct vertices: kept
                 0,  1,  8,  1, 0, 9,                           // edge 0-1 now has three faces: non-manifold
                 10, 11, 12,                                    // coincident corners: dropped
                 2,  2,  3};                                    // repeated index: dropped
    for (auto scheme : {SubdivisionScheme::Loop, SubdivisionScheme::Linear}) {
        const auto result = subdivide(p, scheme, 3);
        EXPECT_EQ(result.droppedTriangles, 2u);
        EXPECT_EQ(result.primitive.triangleCount(), 5u * 64u);
        for (const auto& q : result.primitive.positions)
            EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
        EXPECT_EQ(result.primitive.positions[7], glm::vec3(5, 5, 5)) << "isolated vertices stay";
    }
    EXPECT_THROW(subdivide(p, SubdivisionScheme::Loop, -1), std::invalid_argument);
}

TEST(Subdivision, TriangleCountIsComputedWithoutOverflow) {
    EXPECT_EQ(geometry::subdividedTriangleCount(100'000, 4), 25'600'000u);
    EXPECT_EQ(geometry::subdividedTriangleCount(1u << 28, 12), std::uint64_t{1} << 52);
    EXPECT_EQ(geometry::subdividedTriangleCount(std::uint64_t{1} << 40, 20), UINT64_MAX);
}

} // namespace
} // namespace nacre::test
