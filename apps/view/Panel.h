#pragma once
// The ImGui panel over the image: the scene, errors and messages, the frame's timings and counts,
// the view, exposure and tone map, the environment, what is under the cursor, the light edits and
// the culling overlay. It edits the viewer's state (Viewer::state) and says when the image must be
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
    void drawPick();
    void drawLights();
    void drawCulling();
    std::string lightsTotalText() const;

    Viewer& viewer_;
    const Input& input_;
};

} // namespace nacre::view
