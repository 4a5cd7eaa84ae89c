// The culling overlay (render::CullingOverlay) and the frozen culling camera
// (FrameSettings::cullingView): two spheres, A at the origin and B up and to the right; the scene's
// orthographic camera sees only A. Seen from a camera framing both, with culling frozen at the
// orthographic camera, the Renderer draws A only, and the overlay draws A's box in the visible colour
// and B's (where B would be) in the culled colour; unfrozen, nothing is culled. The overlay only adds
// lines: every pixel it changes has one of its colours.
#include "render/CullingOverlay.h"
#include "render/Renderer.h"
#include "support/GlContext.h"
#include "support/Shapes.h"

#include <gtest/gtest.h>

namespace nacre::test {
namespace {

constexpr int SIZE = 128;

using Rgb = std::array<std::uint8_t, 3>;

struct TwoSpheres {
    scene::Scene scene;
    scene::FlatScene flat;
    std::unique_ptr<render::GpuScene> gpu;
    render::CameraView culling, observer;
};

TwoSpheres twoSpheres() {
    TwoSpheres s;
    scene::Material material;
    material.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    material.metallicFactor = 0.0f;
    s.scene = singleObjectScene(uvSphere(1.0f, 32, 16), material, 1.5f);
    scene::Node b;
    b.name = "B";
    b.mesh = 0;
    b.local[3] = glm::dvec4(4.0, 4.0, 0.0, 1.0);
    s.scene.nodes.push_back(b);
    s.scene.scenes[0].nodes.push_back(static_cast<int>(s.scene.nodes.size() - 1));
    s.flat = scene::flatten(s.scene, 0);
    s.gpu = std::make_unique<render::GpuScene>(s.scene, s.flat);
    s.culling = render::cameraFromScene(s.scene, s.flat, 0, 1.0f); // x, y in [-1.5, 1.5]: A only
    s.observer = render::cameraFramingBounds(s.flat.boundsMin, s.flat.boundsMax, 1.0f);
    return s;
}

struct Frame {
    std::vector<std::uint8_t> pixels; // RGBA8, rows top first
    render::FrameStats stats;
};

Frame renderDisplay(render::Renderer& renderer, const TwoSpheres& s, const render::CameraView* culling) {
    render::LightSet lights;
    lights.lights.push_back(render::defaultDirectionalLight(s.observer));
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    if (culling) settings.cullingView = *culling;
    Frame frame;
    frame.stats = renderer.render(*s.gpu, s.observer, lights, settings);
    frame.pixels = renderer.readDisplay();
    return frame;
}

Rgb at(const std::vector<std::uint8_t>& pixels, int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * SIZE + static_cast<std::size_t>(x));
    return {pixels[i], pixels[i + 1], pixels[i + 2]};
}

// Pixels of `color`, and how many of them lie in the image's upper-right quadrant (rows top first).
std::pair<int, int> countColor(const std::vector<std::uint8_t>& pixels, const Rgb& color) {
    int all = 0, upperRight = 0;
    for (int y = 0; y < SIZE; ++y)
        for (int x = 0; x < SIZE; ++x)
            if (at(pixels, x, y) == color) {
                ++all;
                upperRight += x >= SIZE / 2 && y < SIZE / 2;
            }
    return {all, upperRight};
}

// B's center, projected by the observer (rows top first).
std::pair<int, int> pixelOf(const render::CameraView& view, const glm::dvec3& world) {
    const glm::vec4 clip = view.viewProjection() * glm::vec4(glm::vec3(world - view.eye), 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {static_cast<int>((ndc.x * 0.5f + 0.5f) * SIZE), static_cast<int>((0.5f - ndc.y * 0.5f) * SIZE)};
}

class CullingOverlayGLTest : public GlTest {};

TEST_F(CullingOverlayGLTest, FrozenCullingDropsAndTheOverlayShowsTheDropped) {
    const TwoSpheres s = twoSpheres();
    render::Renderer renderer(gl::defaultShaderRoot());
    const Frame both = renderDisplay(renderer, s, nullptr);
    const Frame frozen = renderDisplay(renderer, s, &s.culling);
    EXPECT_EQ(both.stats.objectsVisible, 2u);
    EXPECT_EQ(frozen.stats.objectsVisible, 1u) << "the frozen orthographic camera sees A only";
    const auto [bx, by] = pixelOf(s.observer, {4.0, 4.0, 0.0});
    ASSERT_GT(bx, SIZE / 2);
    ASSERT_LT(by, SIZE / 2);
    EXPECT_NE(at(both.pixels, bx, by), (Rgb{0, 0, 0})) << "B is drawn when nothing is frozen";
    EXPECT_EQ(at(frozen.pixels, bx, by), (Rgb{0, 0, 0})) << "B is culled by the frozen camera: background";

    render::CullingOverlay overlay(gl::defaultShaderRoot());
    std::vector<std::uint8_t> drawn = frozen.pixels;
    const render::CullingOverlayStats stats =
        overlay.drawOver(drawn, SIZE, SIZE, *s.gpu, s.observer, s.culling);
    EXPECT_EQ(stats.objectsVisible, frozen.stats.objectsVisible)
        << "the overlay's visibility is the Renderer's";
    EXPECT_EQ(stats.objectsCulled, 1u);
    const auto [culled, culledUpperRight] = countColor(drawn, render::OVERLAY_CULLED_COLOR);
    const auto [visible, visibleUpperRight] = countColor(drawn, render::OVERLAY_VISIBLE_COLOR);
    const auto [frustum, frustumUpperRight] = countColor(drawn, render::OVERLAY_FRUSTUM_COLOR);
    std::printf("[ overlay ] %zu lines; pixels: culled %d (%d upper right), visible %d, frustum %d\n",
                stats.lines, culled, culledUpperRight, visible, frustum);
    EXPECT_GT(culled, SIZE / 4) << "B's box in the culled colour";
    EXPECT_EQ(culledUpperRight, culled) << "B's box is up and to the right: rows must not be flipped";
    EXPECT_GT(visible, SIZE / 4) << "A's box in the visible colour";
    EXPECT_LT(visibleUpperRight, visible / 4) << "A is down and to the left";
    EXPECT_GT(frustum, SIZE / 4) << "the frozen frustum is drawn";
    (void)frustumUpperRight;
    // Lines only: a pixel the overlay changed has one of its colours.
    std::vector<Rgb> colors = {render::OVERLAY_CULLED_COLOR, render::OVERLAY_VISIBLE_COLOR,
                               render::OVERLAY_FRUSTUM_COLOR};
    colors.insert(colors.end(), render::OVERLAY_NODE_COLORS.begin(), render::OVERLAY_NODE_COLORS.end());
    int changed = 0;
    for (int y = 0; y < SIZE; ++y)
        for (int x = 0; x < SIZE; ++x) {
            if (at(drawn, x, y) == at(frozen.pixels, x, y)) continue;
            ++changed;
            ASSERT_NE(std::find(colors.begin(), colors.end(), at(drawn, x, y)), colors.end())
                << "pixel " << x << "," << y << " changed to a colour the overlay does not draw";
        }
    EXPECT_LT(changed, SIZE * SIZE / 4) << "the overlay should draw lines, not fill";
}

TEST_F(CullingOverlayGLTest, UnfrozenNothingCulledAndDepthLimit) {
    const TwoSpheres s = twoSpheres();
    render::Renderer renderer(gl::defaultShaderRoot());
    const Frame frame = renderDisplay(renderer, s, nullptr);
    render::CullingOverlay overlay(gl::defaultShaderRoot());
    std::vector<std::uint8_t> drawn = frame.pixels;
    const auto stats = overlay.drawOver(drawn, SIZE, SIZE, *s.gpu, s.observer, s.observer);
    EXPECT_EQ(stats.objectsCulled, 0u);
    EXPECT_EQ(stats.objectsVisible, 2u);
    EXPECT_EQ(countColor(drawn, render::OVERLAY_CULLED_COLOR).first, 0);
    EXPECT_EQ(countColor(drawn, render::OVERLAY_FRUSTUM_COLOR).first, 0)
        << "no frustum of the observer itself";
    EXPECT_GT(countColor(drawn, render::OVERLAY_VISIBLE_COLOR).first, SIZE / 2);

    // Only the root node (two objects fit one leaf of eight): its box in depth 0's colour.
    render::CullingOverlaySettings rootOnly;
    rootOnly.objects = false;
    rootOnly.maxDepth = 0;
    drawn = frame.pixels;
    const auto rootStats = overlay.drawOver(drawn, SIZE, SIZE, *s.gpu, s.observer, s.observer, rootOnly);
    EXPECT_EQ(rootStats.nodesDrawn, 1u);
    EXPECT_EQ(rootStats.lines, 12u);
    EXPECT_GT(countColor(drawn, render::OVERLAY_NODE_COLORS[0]).first, SIZE / 2);
    EXPECT_EQ(countColor(drawn, render::OVERLAY_VISIBLE_COLOR).first, 0);
}

} // namespace
} // namespace nacre::test
