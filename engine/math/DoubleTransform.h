#pragma once
// Double-precision node transforms. glTF scenes can be large (city-scale, or a model far from the
// origin): composing the node hierarchy in double and converting to float only relative to the camera
// keeps the ~1e-7 relative float error from becoming visible jitter at large coordinates.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace nacre::math {

// M = T * R * S, the glTF node transform (glTF 2.0 §3.5.3: "first applies scale, then rotation, then
// translation"). The rotation is normalized first: glTF requires unit quaternions, but files store
// them in float (or normalized integers), so |q| may differ from 1 by rounding.
glm::dmat4 composeTrs(const glm::dvec3& translation, const glm::dquat& rotation, const glm::dvec3& scale);

} // namespace nacre::math
