#pragma once
// Small vector helpers the shaders use (shaders/include/vectors.glsl).

#include "shading/GlslTypes.h"

namespace nacre::shading {

// A unit vector perpendicular to the unit vector n (Duff et al. 2017, JCGT 6(1)): the tangent the
// G-buffer pass falls back to when a mesh's tangent is degenerate.
vec3 anyPerpendicular(vec3 n);

} // namespace nacre::shading
