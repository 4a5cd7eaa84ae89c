#pragma once
// Tangent generation for normal mapping. glTF 2.0 §3.7.2.1: "When tangents are not specified, client
// implementations SHOULD calculate tangents using default MikkTSpace algorithms with the specified
// vertex positions, normals, and texture coordinates associated with the normal texture."
//
// There is no Debian package of mikktspace, so this is a MikkTSpace-equivalent written from the same
// recipe: per-triangle tangent and bitangent from the UV derivatives, projected onto each vertex's
// tangent plane, summed with corner-angle weights, Gram-Schmidt against the normal, handedness
// w = sign(dot(cross(n, t), b)). t is dP/du; b is -dP/dv, "up" in the image, because glTF's v axis
// points down the image while normal maps' +Y points up it (the sign glTF exporters write; a quad
// mapped upright, u along +X and v along -Y, facing +Z, gets t = +X and w = +1; its mirror image w = -1).
// It differs from MikkTSpace in these places:
//   - vertices are welded by exact (position, normal, uv) equality, as MikkTSpace does, but are split
//     only by handedness: MikkTSpace also splits where neighbouring tangent frames differ by more
//     than an angle threshold, which this code does not (one averaged frame per vertex and sign);
//   - the handedness of a corner is measured against the vertex normal (the sign the shader needs to
//     rebuild b = w * cross(n, t)); MikkTSpace takes the sign of the UV area alone. They agree
//     whenever the normals face the side the triangles wind counter-clockwise towards;
//   - triangles with no UV area or no geometric area give no direction; a vertex that only has such
//     triangles gets a tangent perpendicular to its normal (MikkTSpace copies one from a neighbour
//     group when it can);
//   - the arithmetic is in double, so results match MikkTSpace's float output to ~1e-6, not bitwise.

#include "scene/Scene.h"

namespace nacre::geometry {

// Fills primitive.tangents (xyz unit, orthogonal to the normal, w = +-1) from TEXCOORD_<texCoordSet>.
// Vertices whose triangles disagree on handedness (mirrored UVs) are split: new vertices are appended
// and indices rewritten, so that each side keeps its own w. Requires normals and the UV set; throws
// std::invalid_argument when they are missing.
void generateTangents(scene::Primitive& primitive, int texCoordSet = 0);

} // namespace nacre::geometry
