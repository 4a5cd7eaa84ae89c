#pragma once
// A right-handed view matrix (camera looks down its -z, +y up), as gluLookAt, that never returns NaN.

#include <glm/glm.hpp>

namespace nacre::math {

// Below this, |forward x up| / (|forward| |up|) = sin(angle between them) is treated as zero: the up
// vector carries no usable direction. 1e-4 (an angle of 0.006 degrees) is far above float rounding
// of the cross product (~1e-7) and far below any up vector a user means.
inline constexpr float MIN_LOOK_AT_SINE = 1e-4f;

// View matrix looking from eye at target. When up is (nearly) parallel to the view direction, or
// zero, the world axis least aligned with the view direction is used as up instead: the camera keeps
// a valid orthonormal frame, and only its roll (which the caller's up could not define) is chosen
// for it. When eye == target, the view direction is taken as -z (the glTF camera default, §3.10.1).
glm::mat4 lookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up);

} // namespace nacre::math
