#pragma once
// Octahedral unit-vector encoding for the G-buffer (Cigolle, Donow, Evangelakos, Mara, McGuire, Meyer
// 2014, "A Survey of Efficient Representations for Independent Unit Vectors", JCGT 3(2), Listing 1):
// project onto the octahedron |x| + |y| + |z| = 1, unfold the lower half over the upper's corners.
// Two values in [-1, 1] per normal; a UNORM target stores e * 0.5 + 0.5. GLSL twins:
// shaders/include/normal_encoding.glsl.

#include "shading/GlslTypes.h"

namespace nacre::shading {

// (sign(v.x), sign(v.y)) with 0 counted as positive (so the poles and -0 encode deterministically).
vec2 octSignNotZero(vec2 v);
// n need not be unit length (only its direction is kept); the zero vector encodes like (0, 0, -1).
vec2 octEncode(vec3 n);
// e is clamped to [-1, 1]^2 (quantized codes may overshoot); the result has unit length.
vec3 octDecode(vec2 e);

} // namespace nacre::shading
