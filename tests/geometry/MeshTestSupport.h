#pragma once
// Meshes with known topology for the subdivision and displacement tests, and topology checks.

#include "geometry/Subdivision.h"
#include "scene/Scene.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace nacre::test {

// The regular octahedron: 6 vertices of valence 4, 8 outward counter-clockwise faces, closed.
inline scene::Primitive octahedron() {
    scene::Primitive p;
    p.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    p.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    p.texCoords = {std::vector<glm::vec2>(6, glm::vec2(0.5f))};
    return p;
}

// A cube [-h, h]^3 as glTF exporters write it: 24 vertices (4 per face, its own normal and UVs), so
// every edge is a UV seam and a hard normal.
inline scene::Primitive splitCube(float h = 1.0f) {
    scene::Primitive p;
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {1.0f, -1.0f}) {
            glm::vec3 n(0.0f), u(0.0f);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1.0f;
            const glm::vec3 v = glm::cross(n, u);
            const auto base = static_cast<std::uint32_t>(p.positions.size());
            const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            for (const auto& c : corners) {
                p.positions.push_back(h * (n + c[0] * u + c[1] * v));
                p.normals.push_back(n);
                p.texCoords.resize(1);
                p.texCoords[0].push_back({(c[0] + 1) / 2, (1 - c[1]) / 2});
            }
            if (glm::dot(glm::cross(u, v), n) > 0)
                p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
            else
                p.indices.insert(p.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
        }
    return p;
}

// The unit square in XZ facing +Y, n x n quads: vertex (i, j) at (i/n, 0, j/n) with uv (i/n, j/n).
inline scene::Primitive gridPlane(int n) {
    scene::Primitive p;
    p.texCoords.resize(1);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = static_cast<float>(i) / n, z = static_cast<float>(j) / n;
            p.positions.push_back({x, 0.0f, z});
            p.normals.push_back({0, 1, 0});
            p.texCoords[0].push_back({x, z});
        }
    const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            p.indices.insert(p.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j), at(i + 1, j),
                                               at(i, j + 1), at(i + 1, j + 1)});
    return p;
}

// A UV sphere with a seam at u = 0 / 1 (duplicated column) and poles repeated per segment.
inline scene::Primitive seamSphere(float radius, int segments, int rings) {
    scene::Primitive p;
    p.texCoords.resize(1);
    for (int r = 0; r <= rings; ++r) {
        const double theta = std::numbers::pi * r / rings;
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2.0 * std::numbers::pi * s / segments;
            glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            if (r == 0) n = {0, 1, 0};
            if (r == rings) n = {0, -1, 0};
            if (s == segments) n = p.normals[static_cast<std::size_t>(r * (segments + 1))]; // exact seam copy
            p.positions.push_back(radius * n);
            p.normals.push_back(n);
            p.texCoords[0].push_back({static_cast<float>(s) / segments, static_cast<float>(r) / rings});
        }
    }
    const int stride = segments + 1;
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const auto tl = static_cast<std::uint32_t>(r * stride + s), bl = tl + stride, br = bl + 1,
                       tr = tl + 1;
            if (r != 0) p.indices.insert(p.indices.end(), {tl, bl, tr});
            if (r != rings - 1) p.indices.insert(p.indices.end(), {tr, bl, br});
        }
    return p;
}

struct Topology {
    std::size_t vertices = 0; // distinct positions
    std::size_t edges = 0;
    std::size_t boundaryEdges = 0;    // one face
    std::size_t nonManifoldEdges = 0; // more than two faces
    bool consistentlyOriented = true; // every interior edge traversed once each way
    bool closed() const { return boundaryEdges == 0 && nonManifoldEdges == 0 && consistentlyOriented; }
};

// Topology of a primitive welded by position, as a viewer sees its surface.
inline Topology topologyOf(const scene::Primitive& primitive) {
    const geometry::WeldedMesh welded = geometry::weldByPosition(primitive);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t f = 0; f < welded.triangles.size() / 3; ++f)
        for (int k = 0; k < 3; ++k)
            ++directed[{welded.triangles[3 * f + k], welded.triangles[3 * f + (k + 1) % 3]}];
    Topology topology;
    topology.vertices = welded.positions.size();
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> undirected;
    for (const auto& [edge, count] : directed) undirected[std::minmax(edge.first, edge.second)] += count;
    topology.edges = undirected.size();
    for (const auto& [edge, count] : undirected) {
        if (count == 1) ++topology.boundaryEdges;
        if (count > 2) ++topology.nonManifoldEdges;
        if (count == 2) {
            const auto forward = directed.find(edge);
            const auto backward = directed.find({edge.second, edge.first});
            if (forward == directed.end() || backward == directed.end())
                topology.consistentlyOriented = false;
        }
    }
    return topology;
}

} // namespace nacre::test
