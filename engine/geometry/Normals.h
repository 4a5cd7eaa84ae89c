#pragma once
// Vertex normals for primitives that lack them (or that a caller wants smoothed).

#include "scene/Scene.h"

namespace nacre::geometry {

// glTF 2.0 §3.7.2.1: "When normals are not specified, client implementations MUST calculate flat
// normals." De-indexes the primitive so that every triangle owns its 3 vertices (all other attributes
// copied), and gives them the face normal. Zero-area triangles get a stable finite fallback.
void generateFlatNormals(scene::Primitive& primitive);

// How the faces around a vertex vote for its smooth normal (the course's slide "Normales").
enum class NormalWeighting {
    Uniform, // every incident face counts the same: the plain average of unit face normals
    Angle,   // each face weighted by its interior angle at the vertex (independent of tessellation)
    Area,    // each face weighted by its area (the unnormalized cross product)
};

// Replaces primitive.normals with smooth normals. Vertices at exactly the same position are welded
// for the average, so UV seams (split vertices) do not crease the shading. Zero-area faces do not
// vote; a vertex without a voting face, or whose votes cancel, keeps a stable finite fallback.
void computeSmoothNormals(scene::Primitive& primitive, NormalWeighting weighting);

} // namespace nacre::geometry
