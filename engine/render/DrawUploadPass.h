#pragma once
// The visible drawables' per-draw data into FrameResources::drawData, before any pass draws them: each
// skinned drawable's skin matrices made camera-relative (world(joint) * inverseBind with the eye's
// translation taken out, in double, then cast to float, like every model matrix: docs/numerics.md),
// each morphed drawable's targets of non-zero weight as (target, weight) pairs, and the camera-relative
// matrices of each run of visible EXT_mesh_gpu_instancing instances (one instanced draw). Planned only
// for a scene that has some (SceneFeatures::drawData). Untimed: a buffer update, no draw.

#include "render/FramePass.h"

namespace nacre::render {

class DrawUploadPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;
};

// The camera-relative skin matrices and the active morph list of one drawable, appended to `matrices`
// and `morph`; exposed for tests.
// Each drawable's skin matrices start at a multiple of `uniformAlignment` bytes (the draw binds its own
// range of the block).
void appendMotion(const Drawable& drawable, const glm::dvec3& eye, int uniformAlignment,
                  std::vector<glm::mat4>& matrices, std::vector<glm::vec2>& morph, DrawSlot& placed);

// The run of visible instances from `first` that one instanced draw covers (the same node, primitive
// and winding): their camera-relative matrices appended, slots[first] given the run, the others
// marked as drawn by it. Returns the index after the run.
std::size_t appendInstanceRun(std::span<const Drawable* const> visible, std::size_t first,
                              const glm::dvec3& eye, std::vector<glm::mat4>& matrices,
                              std::span<DrawSlot> slots);

} // namespace nacre::render
