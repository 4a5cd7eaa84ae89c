#include "math/DoubleTransform.h"
#include "scene/Scene.h"

#include <numbers>

namespace nacre::scene {

bool validSpotCones(double innerConeAngle, double outerConeAngle) {
    return innerConeAngle >= 0.0 && innerConeAngle < outerConeAngle &&
           outerConeAngle <= std::numbers::pi / 2 + 1e-6;
}

void Node::composeLocal() {
    local = math::composeTrs(translation, rotation, scale);
}

} // namespace nacre::scene
