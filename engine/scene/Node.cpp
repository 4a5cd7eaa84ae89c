#include "math/DoubleTransform.h"
#include "scene/Scene.h"

namespace nacre::scene {

void Node::composeLocal() {
    local = math::composeTrs(translation, rotation, scale);
}

} // namespace nacre::scene
