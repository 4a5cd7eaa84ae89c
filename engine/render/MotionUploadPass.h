#pragma once
// The visible drawables' motion into FrameResources::motion, before any pass draws them: each skinned
// drawable's skin matrices made camera-relative (world(joint) * inverseBind with the eye's
// translation taken out, in double, then cast to float, like every model matrix: docs/numerics.md),
// and each morphed drawable's targets of non-zero weight as (target, weight) pairs. Planned only for a
// scene with motion (SceneFeatures::motion). Untimed: a buffer update, no draw.

#include "render/FramePass.h"

namespace nacre::render {

class MotionUploadPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

// The camera-relative skin matrices and the active morph list of one drawable, appended to `matrices`
// and `morph`; exposed for tests.
void appendMotion(const Drawable& drawable, const glm::dvec3& eye, std::vector<glm::mat4>& matrices,
                  std::vector<glm::vec2>& morph, DrawMotion& placed);

} // namespace nacre::render
