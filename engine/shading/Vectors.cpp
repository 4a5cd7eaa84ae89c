#include "shading/Vectors.h"

namespace nacre::shading {

using namespace glm;

// The body below is, character for character, the one in shaders/include/vectors.glsl.

vec3 anyPerpendicular(vec3 n) {
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float b = n.x * n.y * a;
    return vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
}

} // namespace nacre::shading
