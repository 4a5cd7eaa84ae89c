#pragma once
// Stenciled light volumes (LightCulling::Volumes): the alternative to tiled culling that docs/lights.md
// measures against it. After the lighting pass has put emission, the environment and the full-screen
// lights (directional lights, radii above MAX_VOLUME_RADIUS) into the radiance target, and the
// background pass the environment's background: per local light, its sphere of influence (a polyhedron that
// contains it) drawn twice against the G-buffer's depth: a stencil draw (no color; back faces behind
// the surface +1, front faces behind it -1, so the stencil is non-zero exactly where a surface lies
// inside the volume, the camera inside the volume included), then a lighting draw of its back faces
// where the stencil is non-zero (light_volume.frag, additive blending; it also resets the stencil to
// 0). For PNG output ResolvePass then applies the display transform. Depth clamping keeps a volume
// crossing the near or far plane whole.

#include "render/FramePass.h"

namespace nacre::render {

class LightVolumesPass : public FramePass {
  public:
    void run(const FrameContext& frame) override;

  private:
    void ensureVolumeMesh();

    gl::Buffer lightBuffer_; // the volume lights
    gl::Texture lightTexels_;
    gl::Buffer vertices_, indices_;
    gl::VertexArray vertexArray_;
    GLsizei indexCount_ = 0;
};

} // namespace nacre::render
