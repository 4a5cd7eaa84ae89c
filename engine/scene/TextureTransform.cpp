#include "scene/Scene.h"

#include <cmath>

namespace nacre::scene {

glm::mat3 TextureTransform::matrix() const {
    // KHR_texture_transform's reference GLSL, column by column (glm and GLSL are both column-major):
    // translation * rotation * scale, applied as (matrix * vec3(uv, 1)).xy.
    const float c = std::cos(rotation);
    const float s = std::sin(rotation);
    const glm::mat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 rotationMatrix(c, s, 0, -s, c, 0, 0, 0, 1);
    const glm::mat3 scaleMatrix(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return translation * rotationMatrix * scaleMatrix;
}

bool TextureRef::mapsLike(const TextureRef& other) const {
    if (effectiveTexCoord() != other.effectiveTexCoord()) return false;
    if (transform.has_value() != other.transform.has_value()) return false;
    return !transform || transform->matrix() == other.transform->matrix();
}

} // namespace nacre::scene
