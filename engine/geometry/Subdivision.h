#pragma once
// Subdivision of triangle meshes for displacement (docs/displacement.md): Loop (1987) with boundary
// rules, or linear (each triangle split in four, old vertices kept where they are).
//
// A glTF primitive splits vertices along UV seams and hard normals. The topology is taken on the
// vertices welded by position (within kWeldTolerance of the model's size), so that both sides of a seam move
// together (no cracks), while the attributes (texture coordinates, colors, tangents) are interpolated per
// corner on the unwelded vertices, so that seams stay seams in UV. Every level turns F faces into 4F: child
// 4f+0..3 of face f are (a, m_ab, m_ca), (m_ab, b, m_bc), (m_ca, m_bc, c), (m_ab, m_bc, m_ca).

#include "scene/Scene.h"

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <vector>

namespace nacre::geometry {

enum class SubdivisionScheme { Loop, Linear };

// The welded topology: one vertex per distinct position, the faces in the primitive's order.
struct WeldedMesh {
    std::vector<glm::dvec3> positions;
    std::vector<std::uint32_t> triangles; // 3 per face, into positions
    std::vector<std::uint32_t> weldOf;    // per primitive vertex: its welded vertex
};

struct SubdivisionResult {
    scene::Primitive primitive; // indexed; positions from the welded mesh; no normals (caller's job)
    WeldedMesh welded;
    std::size_t droppedTriangles = 0; // input faces whose corners coincide after welding
};

// F * 4^levels without overflow (saturates at UINT64_MAX): what a subdivision will produce, computed
// before anything is allocated.
std::uint64_t subdividedTriangleCount(std::uint64_t triangles, int levels);

// Called after each level with (level done, levels, triangles now).
using SubdivisionProgress = std::function<void(int, int, std::size_t)>;

// Subdivides `levels` times (0: only welds and re-indexes). Positions are computed in double.
// Loop rules: interior edge 3/8 (a + b) + 1/8 (c + d); interior vertex of valence n
// (1 - n beta) v + beta sum, beta = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n (Loop's own weights);
// an edge with one face (boundary) or more than two (non-manifold) is a crease: midpoint; a vertex
// on exactly two crease edges: 3/4 v + 1/8 (b0 + b1) (the boundary converges to the cubic B-spline
// of the boundary polygon), except where the boundary turns by more than kCornerTurnDegrees, which
// is a corner and stays; a vertex with another number of crease edges (a non-manifold vertex) stays.
// Isolated vertices are kept as they are. Throws std::invalid_argument for levels < 0.
SubdivisionResult subdivide(const scene::Primitive& input, SubdivisionScheme scheme, int levels,
                            const SubdivisionProgress& progress = {});

// A square's corners (90 degrees) stay square; a pentagon (72) or a finer polygon is smoothed.
inline constexpr double kCornerTurnDegrees = 80.0;

// Vertices closer than this fraction of the bounding box diagonal are one welded vertex: exporters
// write the two sides of a seam from separate computations (sin(2 pi) is not sin(0) in float), and
// ~16 float ulps of the model's size cover that without joining distinct vertices of any sane mesh.
inline constexpr double kWeldTolerance = 1e-6;

// Welds by position within kWeldTolerance (exposed for tests); the welded vertex keeps the position of
// its first vertex, and every vertex of a group later gets that same position (no cracks).
WeldedMesh weldByPosition(const scene::Primitive& primitive);

} // namespace nacre::geometry
