// FXAA over a one-sample display frame (render::PostAaPass, shaders/fxaa.frag; docs/antialiasing.md).
// - The GPU pass against its CPU twin (shading::fxaa) on the same 8-bit input: the project's default
//   scene (lit, textured: every luma) and the rotated square (long straight edges).
// - Against exact coverage: FXAA lowers the square's mean edge error below one sample's, and leaves
//   every pixel away from the edge as it was.
// - FXAA runs only where asked, on display frames, and never on the samples of a supersampled image.
#include "RotatedSquare.h"
#include "render/LightData.h"
#include "shading/ColorSpace.h"
#include "shading/Fxaa.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

using namespace square;

float decode(std::uint8_t code) {
    return shading::srgbToLinearChannel(static_cast<float>(code) / 255.0f);
}
std::vector<glm::vec4> displayLinear(const std::vector<std::uint8_t>& codes) {
    std::vector<glm::vec4> image(codes.size() / 4);
    for (std::size_t i = 0; i < image.size(); ++i)
        image[i] = glm::vec4(decode(codes[i * 4]), decode(codes[i * 4 + 1]), decode(codes[i * 4 + 2]),
                             static_cast<float>(codes[i * 4 + 3]) / 255.0f);
    return image;
}

struct TwinDifference {
    int pixelsOverOneStep = 0; // a channel more than one 8-bit step from the twin's
    int maxSteps = 0;
    double meanSteps = 0.0; // over every channel of every pixel
};

// The GPU's FXAA image against the CPU twin run on the same unfiltered frame, in 8-bit sRGB steps.
TwinDifference compareWithTwin(const std::vector<std::uint8_t>& before,
                               const std::vector<std::uint8_t>& after, int width, int height) {
    const std::vector<glm::vec4> twin = shading::fxaa(displayLinear(before), width, height);
    TwinDifference d;
    for (std::size_t i = 0; i < twin.size(); ++i) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const float expected = shading::linearToSrgbChannel(std::clamp(twin[i][c], 0.0f, 1.0f)) * 255.0f;
            const double steps = std::abs(after[i * 4 + c] - expected);
            d.meanSteps += steps / (3.0 * static_cast<double>(twin.size()));
            worst = std::max(worst, static_cast<int>(std::lround(steps)));
        }
        d.maxSteps = std::max(d.maxSteps, worst);
        d.pixelsOverOneStep += worst > 1 ? 1 : 0;
    }
    return d;
}

class FxaaGLTest : public GlTest {};

render::FrameStats renderSquare(SquareScene& s, render::PostAa postAa) {
    render::FrameSettings settings = s.settings(render::Output::Display);
    settings.postAa = postAa;
    return s.renderer.render(s.gpu, s.view, s.noLights, settings);
}

TEST_F(FxaaGLTest, SquareMatchesTheCpuTwinAndLowersTheEdgeError) {
    SquareScene s;
    renderSquare(s, render::PostAa::None);
    const std::vector<std::uint8_t> oneSample = s.renderer.readDisplay();
    const render::FrameStats stats = renderSquare(s, render::PostAa::Fxaa);
    ASSERT_EQ(stats.passes.back().name, "fxaa");
    const std::vector<std::uint8_t> filtered = s.renderer.readDisplay();

    const TwinDifference twin = compareWithTwin(oneSample, filtered, WIDTH, HEIGHT);
    std::cout << "square: " << twin.pixelsOverOneStep << " pixels over one step from the twin, at most "
              << twin.maxSteps << "\n";
    EXPECT_EQ(twin.pixelsOverOneStep, 0);

    // Against exact coverage, in display-linear values (the tone map is none: the value is the coverage).
    const std::vector<double> coverage = math::convexPolygonCoverage(s.imageSquare(), WIDTH, HEIGHT);
    auto red = [](const std::vector<std::uint8_t>& codes) {
        std::vector<float> values(codes.size());
        for (std::size_t i = 0; i < codes.size(); ++i) values[i] = decode(codes[i]);
        return values;
    };
    const EdgeError before = edgeError(red(oneSample), coverage);
    const EdgeError after = edgeError(red(filtered), coverage);
    std::cout << "mean edge error: one sample " << before.mean << ", fxaa " << after.mean << " (max "
              << after.max << ")\n";
    EXPECT_LT(after.mean, 0.8 * before.mean);
    // Away from the edge (a 5x5 neighbourhood all in or all out) nothing changes.
    int interiorChanged = 0, interior = 0;
    for (int y = 2; y < HEIGHT - 2; ++y)
        for (int x = 2; x < WIDTH - 2; ++x) {
            bool flat = true;
            const double first = coverage[static_cast<std::size_t>((y - 2) * WIDTH + x - 2)];
            for (int dy = -2; dy <= 2 && flat; ++dy)
                for (int dx = -2; dx <= 2 && flat; ++dx) {
                    const double c = coverage[static_cast<std::size_t>((y + dy) * WIDTH + x + dx)];
                    flat = (c == 0.0 || c == 1.0) && c == first;
                }
            if (!flat) continue;
            ++interior;
            const std::size_t i = static_cast<std::size_t>(y * WIDTH + x) * 4;
            interiorChanged += std::equal(oneSample.begin() + static_cast<std::ptrdiff_t>(i),
                                          oneSample.begin() + static_cast<std::ptrdiff_t>(i + 4),
                                          filtered.begin() + static_cast<std::ptrdiff_t>(i))
                                   ? 0
                                   : 1;
        }
    EXPECT_GT(interior, WIDTH * HEIGHT / 2);
    EXPECT_EQ(interiorChanged, 0);
}

TEST_F(FxaaGLTest, DefaultSceneMatchesTheCpuTwin) {
    constexpr int W = 192, H = 128;
    const app::LoadedScene loaded =
        app::loadScene(std::filesystem::path(NACRE_SOURCE_DIR) / "assets/default/default.gltf", std::nullopt);
    const render::GpuScene gpu{loaded.scene, loaded.flat};
    const render::CameraView view =
        render::defaultCamera(loaded.scene, loaded.flat, static_cast<float>(W) / static_cast<float>(H));
    render::LightSet lights = render::lightsFromScene(loaded.scene, loaded.flat, view);
    app::addDefaultLight(lights, view, true, false);
    render::Renderer renderer{gl::defaultShaderRoot()};
    render::FrameSettings settings;
    settings.width = W;
    settings.height = H;
    renderer.render(gpu, view, lights, settings);
    const std::vector<std::uint8_t> oneSample = renderer.readDisplay();
    settings.postAa = render::PostAa::Fxaa;
    renderer.render(gpu, view, lights, settings);
    const std::vector<std::uint8_t> filtered = renderer.readDisplay();
    EXPECT_NE(filtered, oneSample); // the scene has edges to filter
    const TwinDifference twin = compareWithTwin(oneSample, filtered, W, H);
    std::cout << "default scene: " << twin.pixelsOverOneStep
              << " pixels over one step from the twin, at most " << twin.maxSteps << ", mean "
              << twin.meanSteps << " steps\n";
    // The GPU filters the 8-bit sRGB texture with its own (finite) weight precision: where a luma test
    // (edge or not, the search's end) sits on its threshold, the two may take different branches and
    // that pixel differ by as much as its neighbourhood's contrast. At most one pixel in a thousand;
    // on average far under one step.
    EXPECT_LE(twin.pixelsOverOneStep, W * H / 1000);
    EXPECT_LT(twin.meanSteps, 0.1);
}

TEST_F(FxaaGLTest, OnlyDisplayFramesOfOneSample) {
    SquareScene s;
    render::FrameSettings settings = s.settings(render::Output::Radiance);
    settings.postAa = render::PostAa::Fxaa;
    s.renderer.render(s.gpu, s.view, s.noLights, settings);
    EXPECT_FALSE(s.renderer.lastPlan().has(render::PassKind::PostAa));
    // The frames of a supersampled image are its samples: no post filter on them.
    settings.output = render::Output::Display;
    const render::FrameStats image =
        s.supersampler.render(s.renderer, s.gpu, s.view, s.noLights, settings, nullptr, 4);
    EXPECT_TRUE(std::none_of(image.passes.begin(), image.passes.end(),
                             [](const render::PassTiming& p) { return p.name == "fxaa"; }));
    // Nothing allocated for it in a frame that does not ask.
    renderSquare(s, render::PostAa::None);
    EXPECT_FALSE(s.renderer.lastPlan().hasTarget(render::TARGET_POST_DISPLAY));
}

} // namespace
} // namespace nacre::test
