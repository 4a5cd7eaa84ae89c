#pragma once
// The ImGui panel over the image: the scene, errors and messages, the frame's timings and counts,
// the view, exposure and tone map, the environment, the animation (its list, play and pause, the
// timeline, the speed), the morph weights, what is under the cursor, the light edits and the culling
// overlay. It edits the viewer's state (Viewer::state) and says when the image must be
// rendered again (Viewer::changed); drawn after the screenshot, it is never in one.

#include "view/Input.h"
#include "view/Viewer.h"

namespace nacre::view {

class Panel {
  public:
    Panel(Viewer& viewer, const Input& input) : viewer_(viewer), input_(input) {}

    void draw(); // one ImGui frame, rendered into the bound (default) framebuffer

  private:
    // The light-count heat map's scale (0 to the frame's largest count, the ramp drawn beside it), or
    // the min..max a position or depth view spans.
    void drawLegend();
    // Shown only for a scene with animations. The edits go to the scene's AnimationPlayer; the next
    // frame poses the scene (Viewer::applyPose).
    void drawAnimation();
    void drawMaterialVariants();
    void drawAnimationList(AnimationPlayer& animation);
    // Every node with morph targets (the viewer has no selection, only the hover pick, which the
    // cursor leaves on its way to the panel): a slider per target, the node under the cursor marked.
    void drawMorphWeights();
    void drawPick();
    void drawLights();
    void drawCulling();
    std::string lightsTotalText() const;

    Viewer& viewer_;
    const Input& input_;
};

} // namespace nacre::view
