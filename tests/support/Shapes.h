#pragma once
// Analytic shapes built in code for GL tests: exact positions and normals, no file involved.

#include "scene/Scene.h"

namespace nacre::test {

// A UV sphere of `radius` at the origin: `segments` around Y, `rings` from pole to pole, with exact
// unit normals and (u, v) texture coordinates.
scene::Primitive uvSphere(float radius, int segments, int rings);

// A scene holding one mesh node (identity transform) of `primitive` with `material`, and an
// orthographic camera on +Z looking down -Z with half-height `ymag`.
scene::Scene singleObjectScene(scene::Primitive primitive, const scene::Material& material, float ymag);

// Adds a light node with the given world transform to scene 0.
void addLight(scene::Scene& scene, const scene::Light& light, const glm::dmat4& world);

} // namespace nacre::test
