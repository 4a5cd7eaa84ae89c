#include "geometry/Subdivision.h"

#include "VertexMath.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace nacre::geometry {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// The edges of a triangle list. Half-edge 3f+k runs from corner k to corner k+1 of face f.
struct EdgeTable {
    std::vector<std::uint32_t> edgeOf;    // per half-edge
    std::vector<std::uint32_t> ends;      // 2 per edge
    std::vector<std::uint32_t> firstHalf; // per edge: its first half-edge
    std::vector<std::uint32_t> faceCount; // per edge (only when asked)
    std::vector<std::uint32_t> opposite;  // 2 per edge: the opposite corners of its first two faces
    std::size_t size() const { return firstHalf.size(); }
};

// Edges found by bucketing half-edges on their smaller vertex (a compressed row per vertex), then a
// short linear search in each bucket: linear time, no hash map, the same ids on every run.
EdgeTable buildEdges(const std::vector<std::uint32_t>& triangles, std::size_t vertexCount, bool withFaces) {
    const std::size_t halfEdges = triangles.size();
    std::vector<std::uint32_t> start(vertexCount + 1, 0);
    auto endsOf = [&](std::size_t h) {
        const std::size_t f = h / 3, k = h % 3;
        const std::uint32_t a = triangles[3 * f + k], b = triangles[3 * f + (k + 1) % 3];
        return a < b ? std::pair{a, b} : std::pair{b, a};
    };
    for (std::size_t h = 0; h < halfEdges; ++h) ++start[endsOf(h).first + 1];
    for (std::size_t v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
    std::vector<std::uint32_t> bucket(halfEdges);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t h = 0; h < halfEdges; ++h)
            bucket[fill[endsOf(h).first]++] = static_cast<std::uint32_t>(h);
    }
    EdgeTable table;
    table.edgeOf.assign(halfEdges, kNone);
    table.ends.reserve(halfEdges); // about 2/3 of that is used on a closed mesh
    table.firstHalf.reserve(halfEdges / 2 + 1);
    for (std::size_t v = 0; v < vertexCount; ++v) {
        for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) {
            const std::uint32_t h = bucket[i];
            const std::uint32_t other = endsOf(h).second;
            std::uint32_t edge = kNone;
            for (std::uint32_t j = start[v]; j < i; ++j)
                if (endsOf(bucket[j]).second == other) {
                    edge = table.edgeOf[bucket[j]];
                    break;
                }
            if (edge == kNone) {
                edge = static_cast<std::uint32_t>(table.firstHalf.size());
                table.firstHalf.push_back(h);
                table.ends.push_back(static_cast<std::uint32_t>(v));
                table.ends.push_back(other);
            }
            table.edgeOf[h] = edge;
        }
    }
    if (withFaces) {
        table.faceCount.assign(table.size(), 0);
        table.opposite.assign(2 * table.size(), kNone);
        for (std::size_t h = 0; h < halfEdges; ++h) {
            const std::uint32_t e = table.edgeOf[h];
            const std::uint32_t opposite = triangles[3 * (h / 3) + (h % 3 + 2) % 3];
            if (table.faceCount[e] < 2) table.opposite[2 * e + table.faceCount[e]] = opposite;
            ++table.faceCount[e];
        }
    }
    return table;
}

double loopBeta(std::size_t n) {
    const double c = 3.0 / 8.0 + 0.25 * std::cos(2.0 * std::numbers::pi / static_cast<double>(n));
    return (5.0 / 8.0 - c * c) / static_cast<double>(n);
}

// One level on the welded mesh: new positions (old vertices first, then one per edge) and faces.
void subdivideWeldedLevel(WeldedMesh& mesh, const EdgeTable& edges, SubdivisionScheme scheme) {
    const std::size_t V = mesh.positions.size(), E = edges.size(), F = mesh.triangles.size() / 3;
    const std::vector<glm::dvec3>& p = mesh.positions;
    std::vector<glm::dvec3> next(V + E);
    const double cornerCos = std::cos(kCornerTurnDegrees * std::numbers::pi / 180.0);

    if (scheme == SubdivisionScheme::Linear) {
        for (std::size_t v = 0; v < V; ++v) next[v] = p[v];
    } else {
        std::vector<std::uint32_t> valence(V, 0), creases(V, 0);
        std::vector<glm::dvec3> sum(V, glm::dvec3(0.0));
        std::vector<std::uint32_t> creaseNeighbour(2 * V, kNone);
        for (std::size_t e = 0; e < E; ++e) {
            const std::uint32_t a = edges.ends[2 * e], b = edges.ends[2 * e + 1];
            ++valence[a];
            ++valence[b];
            sum[a] += p[b];
            sum[b] += p[a];
            if (edges.faceCount[e] != 2) {
                if (creases[a] < 2) creaseNeighbour[2 * a + creases[a]] = b;
                if (creases[b] < 2) creaseNeighbour[2 * b + creases[b]] = a;
                ++creases[a];
                ++creases[b];
            }
        }
        for (std::size_t v = 0; v < V; ++v) {
            next[v] = p[v]; // isolated, non-manifold and corner vertices stay
            if (valence[v] == 0) continue;
            if (creases[v] == 0) {
                const double beta = loopBeta(valence[v]);
                next[v] = (1.0 - static_cast<double>(valence[v]) * beta) * p[v] + beta * sum[v];
            } else if (creases[v] == 2) {
                const glm::dvec3& b0 = p[creaseNeighbour[2 * v]];
                const glm::dvec3& b1 = p[creaseNeighbour[2 * v + 1]];
                const glm::dvec3 in = p[v] - b0, out = b1 - p[v];
                const double lengths = glm::length(in) * glm::length(out);
                const bool corner = !(lengths > 0.0) || glm::dot(in, out) < cornerCos * lengths;
                if (!corner) next[v] = 0.75 * p[v] + 0.125 * (b0 + b1);
            }
        }
    }
    for (std::size_t e = 0; e < E; ++e) {
        const glm::dvec3& a = p[edges.ends[2 * e]];
        const glm::dvec3& b = p[edges.ends[2 * e + 1]];
        if (scheme == SubdivisionScheme::Loop && edges.faceCount[e] == 2)
            next[V + e] = 0.375 * (a + b) + 0.125 * (p[edges.opposite[2 * e]] + p[edges.opposite[2 * e + 1]]);
        else
            next[V + e] = 0.5 * (a + b);
    }
    mesh.positions = std::move(next);
    (void)F;
}

// The four children of every face, new vertex of edge e = base + e.
std::vector<std::uint32_t> splitFaces(const std::vector<std::uint32_t>& triangles, const EdgeTable& edges,
                                      std::uint32_t base) {
    const std::size_t F = triangles.size() / 3;
    std::vector<std::uint32_t> children;
    children.reserve(12 * F);
    for (std::size_t f = 0; f < F; ++f) {
        const std::uint32_t a = triangles[3 * f], b = triangles[3 * f + 1], c = triangles[3 * f + 2];
        const std::uint32_t ab = base + edges.edgeOf[3 * f], bc = base + edges.edgeOf[3 * f + 1],
                            ca = base + edges.edgeOf[3 * f + 2];
        children.insert(children.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    return children;
}

template <typename T> void appendMidpoints(std::vector<T>& values, const EdgeTable& edges) {
    if (values.empty()) return;
    const std::size_t old = values.size();
    values.resize(old + edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e)
        values[old + e] = (values[edges.ends[2 * e]] + values[edges.ends[2 * e + 1]]) * 0.5f;
}

struct Vec3Hash {
    std::size_t operator()(const glm::vec3& p) const {
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof(bits));
        return (std::size_t{bits[0]} * 73856093u) ^ (std::size_t{bits[1]} * 19349663u) ^
               (std::size_t{bits[2]} * 83492791u);
    }
};

} // namespace

std::uint64_t subdividedTriangleCount(std::uint64_t triangles, int levels) {
    std::uint64_t count = triangles;
    for (int i = 0; i < levels; ++i) {
        if (count > std::numeric_limits<std::uint64_t>::max() / 4)
            return std::numeric_limits<std::uint64_t>::max();
        count *= 4;
    }
    return count;
}

WeldedMesh weldByPosition(const scene::Primitive& primitive) {
    WeldedMesh mesh;
    const std::size_t count = primitive.positions.size();
    mesh.weldOf.resize(count);
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const glm::vec3& p : primitive.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const double tolerance = count > 0 ? kWeldTolerance * glm::length(hi - lo) : 0.0;
    if (!(tolerance > 0.0) || !std::isfinite(tolerance)) {
        // One point, or all at the same place: exact equality (-0.0 and +0.0 are the same place).
        std::unordered_map<glm::vec3, std::uint32_t, Vec3Hash> groupOf;
        for (std::size_t v = 0; v < count; ++v) {
            glm::vec3 key = primitive.positions[v];
            for (int i = 0; i < 3; ++i)
                if (key[i] == 0.0f) key[i] = 0.0f;
            const auto [it, inserted] =
                groupOf.emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
            if (inserted) mesh.positions.push_back(glm::dvec3(primitive.positions[v]));
            mesh.weldOf[v] = it->second;
        }
    } else {
        // Cells of the tolerance's size; a point joins the first welded vertex within the tolerance in
        // its own or a neighbouring cell (so that points straddling a cell border still weld).
        struct CellHash {
            std::size_t operator()(const glm::i64vec3& c) const {
                return static_cast<std::size_t>(c.x * 73856093ll ^ c.y * 19349663ll ^ c.z * 83492791ll);
            }
        };
        std::unordered_map<glm::i64vec3, std::vector<std::uint32_t>, CellHash> cells;
        cells.reserve(count);
        const double tolerance2 = tolerance * tolerance;
        for (std::size_t v = 0; v < count; ++v) {
            const glm::dvec3 p(primitive.positions[v]);
            const glm::i64vec3 cell(glm::floor((p - lo) / tolerance));
            std::uint32_t found = kNone;
            for (int dz = -1; dz <= 1 && found == kNone; ++dz)
                for (int dy = -1; dy <= 1 && found == kNone; ++dy)
                    for (int dx = -1; dx <= 1 && found == kNone; ++dx) {
                        const auto it = cells.find(cell + glm::i64vec3(dx, dy, dz));
                        if (it == cells.end()) continue;
                        for (const std::uint32_t w : it->second) {
                            const glm::dvec3 d = mesh.positions[w] - p;
                            if (glm::dot(d, d) <= tolerance2) {
                                found = w;
                                break;
                            }
                        }
                    }
            if (found == kNone) {
                found = static_cast<std::uint32_t>(mesh.positions.size());
                mesh.positions.push_back(p);
                cells[cell].push_back(found);
            }
            mesh.weldOf[v] = found;
        }
    }
    mesh.triangles.reserve(primitive.triangleCount() * 3);
    for (std::size_t t = 0; t < primitive.triangleCount(); ++t)
        for (std::size_t k = 0; k < 3; ++k)
            mesh.triangles.push_back(mesh.weldOf[cornerVertex(primitive, t, k)]);
    return mesh;
}

SubdivisionResult subdivide(const scene::Primitive& input, SubdivisionScheme scheme, int levels,
                            const SubdivisionProgress& progress) {
    if (levels < 0) throw std::invalid_argument("subdivide: negative level count");
    SubdivisionResult result;
    WeldedMesh& welded = result.welded;
    welded = weldByPosition(input);

    scene::Primitive& out = result.primitive;
    out.material = input.material;
    out.positions = input.positions; // replaced from the welded mesh at the end
    out.texCoords = input.texCoords;
    out.colors = input.colors;
    out.tangents = input.tangents;
    std::vector<std::uint32_t>& corners = out.indices; // the attribute (unwelded) faces

    // Faces whose corners coincide once welded have no edges to split: dropped.
    {
        std::vector<std::uint32_t> keptWelded, keptCorners;
        keptWelded.reserve(welded.triangles.size());
        keptCorners.reserve(welded.triangles.size());
        for (std::size_t t = 0; t < input.triangleCount(); ++t) {
            const std::uint32_t* w = &welded.triangles[3 * t];
            if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) {
                ++result.droppedTriangles;
                continue;
            }
            keptWelded.insert(keptWelded.end(), w, w + 3);
            for (std::size_t k = 0; k < 3; ++k) keptCorners.push_back(cornerVertex(input, t, k));
        }
        welded.triangles = std::move(keptWelded);
        corners = std::move(keptCorners);
    }

    for (int level = 0; level < levels; ++level) {
        const std::size_t V = welded.positions.size();
        const EdgeTable weldedEdges = buildEdges(welded.triangles, V, scheme == SubdivisionScheme::Loop);
        subdivideWeldedLevel(welded, weldedEdges, scheme);
        welded.triangles = splitFaces(welded.triangles, weldedEdges, static_cast<std::uint32_t>(V));

        const std::size_t A = out.positions.size();
        const EdgeTable cornerEdges = buildEdges(corners, A, false);
        for (auto& set : out.texCoords) appendMidpoints(set, cornerEdges);
        appendMidpoints(out.colors, cornerEdges);
        if (!out.tangents.empty()) {
            out.tangents.resize(A + cornerEdges.size());
            for (std::size_t e = 0; e < cornerEdges.size(); ++e) {
                const glm::vec4 a = out.tangents[cornerEdges.ends[2 * e]],
                                b = out.tangents[cornerEdges.ends[2 * e + 1]];
                out.tangents[A + e] =
                    glm::vec4(0.5f * (glm::vec3(a) + glm::vec3(b)), a.w + b.w >= 0.0f ? 1.0f : -1.0f);
            }
        }
        welded.weldOf.resize(A + cornerEdges.size());
        for (std::size_t e = 0; e < cornerEdges.size(); ++e)
            welded.weldOf[A + e] =
                static_cast<std::uint32_t>(V) + weldedEdges.edgeOf[cornerEdges.firstHalf[e]];
        out.positions.resize(A + cornerEdges.size()); // filled below
        corners = splitFaces(corners, cornerEdges, static_cast<std::uint32_t>(A));
        if (progress) progress(level + 1, levels, corners.size() / 3);
    }

    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (std::size_t v = 0; v < out.positions.size(); ++v) {
        out.positions[v] = glm::vec3(welded.positions[welded.weldOf[v]]);
        lo = glm::min(lo, out.positions[v]);
        hi = glm::max(hi, out.positions[v]);
    }
    if (!out.positions.empty()) {
        out.boundsMin = lo;
        out.boundsMax = hi;
    }
    return result;
}

} // namespace nacre::geometry
