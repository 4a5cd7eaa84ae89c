#pragma once
// A debug view of the frame's frustum culling, drawn as lines over an image the Renderer made: the
// object BVH's node boxes (coloured by depth), every object's box in the visible or the culled
// colour, and the culling camera's frustum when it is not the camera the image is seen through.
//
// Culled objects lie outside the culling frustum, so from the culling camera itself only the edges
// of their boxes can show. The usual way to see them (and the one nacre-view takes) is to freeze the
// culling camera (FrameSettings::cullingView) and move the observer away: the Renderer then draws
// only what the frozen frustum keeps, and this overlay shows what it dropped. The visibility is the
// Renderer's own: the same ObjectBvh::cull call on the same camera-relative planes
// (render::visibleDrawables).
//
// Lines are drawn without a depth test (an X-ray view: boxes behind geometry stay visible), 1 pixel
// wide (core profile), in display-referred 8-bit colours written as they are, so a test can look
// for the exact bytes below.

#include "gl/Objects.h"
#include "gl/Program.h"
#include "render/CameraView.h"
#include "render/GpuScene.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace nacre::render {

// 8-bit sRGB colours of the overlay's lines.
inline constexpr std::array<std::uint8_t, 3> OVERLAY_VISIBLE_COLOR = {64, 255, 96}; // an object drawn
inline constexpr std::array<std::uint8_t, 3> OVERLAY_CULLED_COLOR = {255, 40, 40};  // an object dropped
inline constexpr std::array<std::uint8_t, 3> OVERLAY_FRUSTUM_COLOR = {255, 255, 255};
// Node boxes by depth (root first, then cycling): blues, purples and cyans, apart from the object
// colours' green and red.
inline constexpr std::array<std::array<std::uint8_t, 3>, 5> OVERLAY_NODE_COLORS = {
    {{80, 120, 255}, {190, 110, 255}, {60, 210, 255}, {150, 150, 255}, {255, 140, 230}}};

struct CullingOverlaySettings {
    bool nodes = true;   // the object BVH's node boxes
    int maxDepth = 6;    // nodes deeper than this are not drawn (< 0: every depth)
    bool objects = true; // each object's box, visible or culled
    bool frustum = true; // the culling camera's frustum (only when it is not the observer's camera)
};

struct CullingOverlayStats {
    std::size_t objectsVisible = 0, objectsCulled = 0; // as the culling camera's frustum decides
    std::size_t nodesDrawn = 0, treeDepth = 0;         // treeDepth: the deepest node's depth (root 0)
    std::size_t lines = 0;
};

class CullingOverlay {
  public:
    // Builds its program (gl::ShaderCompileError on failure): a viewer's shader reload finds a broken
    // overlay shader when it makes the overlay, not in the middle of a frame.
    explicit CullingOverlay(const std::filesystem::path& shaderRoot);

    // Draws into `framebuffer` (its colour attachment 0, width x height), seen through `observer`,
    // with visibility decided by `culling` (the observer itself when culling is not frozen).
    // topRowFirst: the target holds an image uploaded top row first (Renderer::readDisplay's rows), so
    // clip-space y is negated.
    CullingOverlayStats draw(const GpuScene& scene, const CameraView& observer, const CameraView& culling,
                             GLuint framebuffer, int width, int height,
                             const CullingOverlaySettings& settings = {}, bool topRowFirst = false);

    // The same over an RGBA8 image, rows top to bottom (as Renderer::readDisplay returns it): uploaded
    // to a texture, drawn over, read back into `rgba`.
    CullingOverlayStats drawOver(std::vector<std::uint8_t>& rgba, int width, int height,
                                 const GpuScene& scene, const CameraView& observer, const CameraView& culling,
                                 const CullingOverlaySettings& settings = {});

  private:
    gl::Program program_;
    gl::VertexArray vertexArray_;
    gl::Buffer vertices_;
    gl::Texture image_;
    gl::Framebuffer imageFramebuffer_;
    int imageWidth_ = 0, imageHeight_ = 0;
};

// True when the two cameras see the same frustum (eye, orientation and projection equal).
bool sameFrustum(const CameraView& a, const CameraView& b);

} // namespace nacre::render
