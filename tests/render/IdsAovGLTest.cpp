// --aov node and material: the glTF node and material index of each pixel's surface, -1 on the
// background. Held to an independent reference, a CPU ray cast through each pixel's center
// (app::ScenePicker, the triangle BVHs of --pick): every pixel agrees but where the two disagree on
// which triangle covers a pixel center lying on an edge, and there the GPU's id is one a neighbouring
// pixel also has. Then the kept AOVs (FrameSettings::keptAovs, Renderer::renderKeptAov): read after a
// display frame from its G-buffer, equal to the AOV frames of the same view, and the display frame
// itself unchanged by keeping them.
#include "common/ScenePick.h"
#include "render/Renderer.h"
#include "support/GlContext.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <iostream>
#include <optional>
#include <stdexcept>

namespace nacre::test {
namespace {

constexpr int WIDTH = 160, HEIGHT = 90;
// Pixels whose center the CPU and GPU may assign to different triangles: on a shared edge, or on an
// object's outline (none, measured at 160x90 on llvmpipe; the bound allows another rasterizer's edge
// rules). A wrong id (one draw's uniform, a swapped channel) would change whole objects.
constexpr double MAX_EDGE_DISAGREEMENT = 0.02;

struct Frame {
    app::LoadedScene loaded =
        app::loadScene(std::filesystem::path(NACRE_SOURCE_DIR) / "assets/default/default.gltf", std::nullopt);
    render::GpuScene gpu{loaded.scene, loaded.flat};
    render::CameraView view = render::defaultCamera(loaded.scene, loaded.flat,
                                                    static_cast<float>(WIDTH) / static_cast<float>(HEIGHT));
    render::LightSet lights = render::lightsFromScene(loaded.scene, loaded.flat, view);
    render::Renderer renderer{gl::defaultShaderRoot()};

    render::FrameSettings settings(render::Output output) const {
        render::FrameSettings s;
        s.width = WIDTH;
        s.height = HEIGHT;
        s.output = output;
        return s;
    }
    std::vector<float> aovFrame(render::Aov aov) {
        render::FrameSettings s = settings(render::Output::AovImage);
        s.aov = aov;
        renderer.render(gpu, view, lights, s);
        return renderer.readLinear();
    }
};

int neighbourHas(const std::vector<float>& ids, int x, int y, float id) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= WIDTH || ny >= HEIGHT || (dx == 0 && dy == 0)) continue;
            if (ids[static_cast<std::size_t>(ny * WIDTH + nx) * 4] == id) return 1;
        }
    return 0;
}

class IdsAovGLTest : public GlTest {};

TEST_F(IdsAovGLTest, NamesParse) {
    EXPECT_EQ(render::parseAov("node"), render::Aov::Node);
    EXPECT_EQ(render::parseAov("material"), render::Aov::Material);
}

struct IdCount {
    int covered = 0, background = 0, disagreements = 0;
    std::vector<float> nodes;
};

// The node and material AOVs of f's view against the ray cast through each pixel's center.
IdCount compareWithRayCast(Frame& f) {
    IdCount count;
    count.nodes = f.aovFrame(render::Aov::Node);
    const std::vector<float>& nodes = count.nodes;
    const std::vector<float> materials = f.aovFrame(render::Aov::Material);
    const app::ScenePicker picker(f.loaded, f.gpu);
    for (int y = 0; y < HEIGHT; ++y) {
        for (int x = 0; x < WIDTH; ++x) {
            // The AOV's rows run top to bottom, as the picker's y.
            const std::size_t i = static_cast<std::size_t>(y * WIDTH + x) * 4;
            const app::PickResult picked = picker.pick(f.view, WIDTH, HEIGHT, x, y);
            const float node = picked ? static_cast<float>(picked.node) : -1.0f;
            const float material = picked ? static_cast<float>(picked.material) : -1.0f;
            // Every channel holds the index (or -1), alpha the coverage.
            EXPECT_EQ(nodes[i], nodes[i + 1]);
            EXPECT_EQ(nodes[i], nodes[i + 2]);
            EXPECT_TRUE(nodes[i + 3] == 0.0f || nodes[i + 3] == 1.0f);
            if (nodes[i + 3] == 0.0f) {
                EXPECT_EQ(nodes[i], -1.0f) << x << "," << y;
                EXPECT_EQ(materials[i], -1.0f) << x << "," << y;
                ++count.background;
            } else {
                ++count.covered;
                EXPECT_EQ(std::floor(nodes[i]), nodes[i]);
                EXPECT_GE(nodes[i], 0.0f);
            }
            if (nodes[i] == node && materials[i] == material) continue;
            ++count.disagreements;
            // An edge: the GPU's surface is one a neighbour shows too (or the background beside an
            // outline), and the picker's also.
            EXPECT_TRUE(neighbourHas(nodes, x, y, nodes[i]) && neighbourHas(nodes, x, y, node))
                << "pixel " << x << "," << y << ": GPU node " << nodes[i] << ", ray cast " << node;
        }
    }
    std::cout << count.covered << " covered, " << count.background << " background, " << count.disagreements
              << " edge pixels where the ids and the ray cast disagree\n";
    EXPECT_LE(count.disagreements, static_cast<int>(MAX_EDGE_DISAGREEMENT * WIDTH * HEIGHT));
    return count;
}

// The scene's own camera: every object in view, the ground behind them.
TEST_F(IdsAovGLTest, NodeAndMaterialMatchARayCastThroughEachPixel) {
    Frame f;
    ASSERT_GE(f.loaded.flat.meshes.size(), 10u); // several objects, each its own node and material
    const IdCount count = compareWithRayCast(f);
    EXPECT_GT(count.covered, WIDTH * HEIGHT / 4);
    for (const auto& instance : f.loaded.flat.meshes) // each mesh node shows up somewhere
        EXPECT_NE(std::find(count.nodes.begin(), count.nodes.end(), static_cast<float>(instance.node)),
                  count.nodes.end())
            << "node " << instance.node;
}

// The whole scene framed from afar: its outline against the background (-1).
TEST_F(IdsAovGLTest, BackgroundIsMinusOne) {
    Frame f;
    f.view = render::cameraFramingBounds(f.loaded.flat.boundsMin, f.loaded.flat.boundsMax,
                                         static_cast<float>(WIDTH) / static_cast<float>(HEIGHT));
    const IdCount count = compareWithRayCast(f);
    EXPECT_GT(count.background, WIDTH * HEIGHT / 2);
    EXPECT_GT(count.covered, 0);
}

TEST_F(IdsAovGLTest, KeptAovsEqualTheirAovFramesAndLeaveTheDisplayAsItWas) {
    Frame f;
    const std::vector<render::Aov> kept = {render::Aov::Depth, render::Aov::Normal, render::Aov::Albedo,
                                           render::Aov::Node, render::Aov::Material};
    f.renderer.render(f.gpu, f.view, f.lights, f.settings(render::Output::Display));
    const std::vector<std::uint8_t> plainDisplay = f.renderer.readDisplay();

    std::vector<std::vector<float>> frames;
    for (const render::Aov aov : kept) frames.push_back(f.aovFrame(aov));

    render::FrameSettings keeping = f.settings(render::Output::Display);
    for (const render::Aov aov : kept) keeping.keptAovs |= render::aovBit(aov);
    f.renderer.render(f.gpu, f.view, f.lights, keeping);
    EXPECT_EQ(f.renderer.readDisplay(), plainDisplay);
    for (std::size_t k = 0; k < kept.size(); ++k)
        EXPECT_EQ(f.renderer.renderKeptAov(kept[k]), frames[k]) << "AOV " << static_cast<int>(kept[k]);
    // The display stays readable after them.
    EXPECT_EQ(f.renderer.readDisplay(), plainDisplay);

    EXPECT_THROW(f.renderer.renderKeptAov(render::Aov::Roughness), std::logic_error);
    f.renderer.render(f.gpu, f.view, f.lights, f.settings(render::Output::Display));
    EXPECT_THROW(f.renderer.renderKeptAov(render::Aov::Depth), std::logic_error);
}

} // namespace
} // namespace nacre::test
