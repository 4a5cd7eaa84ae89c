// Supersampled frames (render::Supersampler, docs/antialiasing.md) against exact coverage: a white
// emissive square turned by an irrational angle (assets/antialiasing/rotated-square.gltf), whose area
// in each pixel math::convexPolygonCoverage computes from its projected corners.
// - The CPU twin: the N-sample value of a pixel is the fraction of the pattern's points (pixel center
//   + offset, subpixelPattern) inside the square. Radiance frames equal it at every pixel but those
//   with a sample on an edge (where the rasterizer's tie rule decides).
// - Error against exact coverage falls with N; one sample is the unjittered frame.
// - Display frames: averaged in display-linear values (after the display transform, before the sRGB
//   curve), not in sRGB codes.
// - Depth never blends: an N-sample depth AOV is the one frame at the offset nearest the center.
#include "RotatedSquare.h"
#include "math/PolygonCoverage.h"
#include "render/SubpixelJitter.h"
#include "render/Supersampler.h"
#include "shading/ColorSpace.h"
#include "support/GlContext.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace nacre::test {
namespace {

using namespace square;

bool insideConvex(const std::vector<glm::dvec2>& polygon, glm::dvec2 p, double& nearestEdge) {
    bool inside = true;
    nearestEdge = 1e300;
    const double orientation = math::signedArea(polygon) > 0.0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        const double side =
            orientation * ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / glm::length(b - a);
        nearestEdge = std::min(nearestEdge, std::abs(side));
        inside = inside && side >= 0.0;
    }
    return inside;
}

struct Twin {
    std::vector<double> value; // the fraction of samples inside
    std::vector<bool> onEdge;  // a sample within 1e-3 pixel of an edge: the rasterizer's tie rule decides
};

Twin cpuTwin(const std::vector<glm::dvec2>& square, int samples) {
    const std::vector<glm::dvec2> pattern = render::subpixelPattern(samples);
    Twin twin{std::vector<double>(WIDTH * HEIGHT, 0.0), std::vector<bool>(WIDTH * HEIGHT, false)};
    for (int y = 0; y < HEIGHT; ++y)
        for (int x = 0; x < WIDTH; ++x) {
            int inside = 0;
            for (const glm::dvec2& offset : pattern) {
                double distance = 0.0;
                inside += insideConvex(square, glm::dvec2(x + 0.5, y + 0.5) + offset, distance) ? 1 : 0;
                if (distance < 1e-3) twin.onEdge[static_cast<std::size_t>(y * WIDTH + x)] = true;
            }
            twin.value[static_cast<std::size_t>(y * WIDTH + x)] = static_cast<double>(inside) / samples;
        }
    return twin;
}

class SupersamplingGLTest : public GlTest {};

TEST_F(SupersamplingGLTest, RadianceEqualsTheCpuTwinAndApproachesExactCoverage) {
    SquareScene s;
    const std::vector<glm::dvec2> square = s.imageSquare();
    const std::vector<double> coverage = math::convexPolygonCoverage(square, WIDTH, HEIGHT);
    double previousMean = 1.0;
    for (const int samples : {1, 2, 4, 8, 16}) {
        const render::FrameStats stats = s.render(render::Output::Radiance, samples);
        EXPECT_EQ(stats.samples, samples);
        const std::vector<float> radiance = s.supersampler.readLinear();
        const Twin twin = cpuTwin(square, samples);
        int mismatched = 0, ties = 0;
        for (std::size_t i = 0; i < coverage.size(); ++i) {
            if (twin.onEdge[i]) {
                ++ties;
                continue;
            }
            if (std::abs(static_cast<double>(radiance[i * 4]) - twin.value[i]) > 1e-6) ++mismatched;
            // Premultiplied radiance: the alpha is the coverage too.
            if (std::abs(static_cast<double>(radiance[i * 4 + 3]) - twin.value[i]) > 1e-6) ++mismatched;
        }
        EXPECT_EQ(mismatched, 0) << samples << " samples";
        EXPECT_LT(ties, WIDTH * HEIGHT / 200) << samples << " samples";
        const EdgeError error = edgeError(radiance, coverage);
        EXPECT_GT(error.pixels, 150);
        std::cout << samples << " samples: mean edge error " << error.mean << ", max " << error.max << "\n";
        EXPECT_LT(error.mean, previousMean) << samples << " samples"; // falls with every doubling
        EXPECT_LE(error.max, 1.0);
        previousMean = error.mean;
        // One sample: each pixel is in or out (error up to 1); many: the box filter's estimate.
        if (samples == 1) {
            EXPECT_GT(error.mean, 0.15);
        }
        if (samples == 16) {
            EXPECT_LT(error.mean, 0.05);
            EXPECT_LT(error.max, 0.25);
        }
    }
}

// The deferred frames add themselves to the renderer's sum; forward frames are added by the
// accumulator's pass: the same means, display and radiance.
TEST_F(SupersamplingGLTest, RendererSumAndAccumulatorPassAgree) {
    SquareScene s;
    for (const render::Output output : {render::Output::Radiance, render::Output::Display}) {
        render::FrameSettings settings = s.settings(output);
        const render::FrameStats deferred =
            s.supersampler.render(s.renderer, s.gpu, s.view, s.noLights, settings, nullptr, 8);
        EXPECT_TRUE(s.renderer.lastPlan().sumsSamples);
        EXPECT_TRUE(std::none_of(deferred.passes.begin(), deferred.passes.end(),
                                 [](const render::PassTiming& p) { return p.name == "sample_accumulate"; }));
        const auto deferredDisplay =
            output == render::Output::Display ? s.supersampler.readDisplay() : std::vector<std::uint8_t>{};
        const auto deferredRadiance =
            output == render::Output::Radiance ? s.supersampler.readLinear() : std::vector<float>{};
        settings.path = render::RenderPath::Forward;
        const render::FrameStats forward =
            s.supersampler.render(s.renderer, s.gpu, s.view, s.noLights, settings, nullptr, 8);
        EXPECT_FALSE(s.renderer.lastPlan().sumsSamples);
        EXPECT_TRUE(std::any_of(forward.passes.begin(), forward.passes.end(),
                                [](const render::PassTiming& p) { return p.name == "sample_accumulate"; }));
        if (output == render::Output::Display) {
            EXPECT_EQ(s.supersampler.readDisplay(), deferredDisplay);
        } else {
            EXPECT_EQ(s.supersampler.readLinear(), deferredRadiance);
        }
    }
}

TEST_F(SupersamplingGLTest, OneSampleIsTheUnjitteredFrame) {
    SquareScene s;
    const render::FrameStats stats = s.render(render::Output::Radiance, 1);
    EXPECT_EQ(stats.samples, 1);
    const std::vector<float> viaSupersampler = s.supersampler.readLinear();
    s.renderer.render(s.gpu, s.view, s.noLights, s.settings(render::Output::Radiance));
    EXPECT_EQ(viaSupersampler, s.renderer.readLinear());
    EXPECT_EQ(s.supersampler.bytes(), 0u); // nothing allocated for one sample
}

float srgbToLinear(std::uint8_t code) {
    return shading::srgbToLinearChannel(static_cast<float>(code) / 255.0f);
}

TEST_F(SupersamplingGLTest, DisplayAveragesInDisplayLinearValues) {
    SquareScene s;
    const std::vector<glm::dvec2> square = s.imageSquare();
    constexpr int SAMPLES = 8;
    const render::FrameStats stats = s.render(render::Output::Display, SAMPLES);
    ASSERT_EQ(stats.passes.back().name, "sample_resolve");
    const std::vector<std::uint8_t> display = s.supersampler.readDisplay();
    const Twin twin = cpuTwin(square, SAMPLES);
    int partial = 0;
    for (std::size_t i = 0; i < twin.value.size(); ++i) {
        if (twin.onEdge[i]) continue;
        const double fraction = twin.value[i];
        partial += fraction > 0.0 && fraction < 1.0 ? 1 : 0;
        // The display image is opaque (black behind the square). Its samples are 0 or 1 in
        // display-linear values: their mean is the fraction, stored through the sRGB curve, which one
        // 8-bit step resolves to within 0.01 of linear value at most (at the top of the curve).
        EXPECT_EQ(display[i * 4 + 3], 255) << i;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(srgbToLinear(display[i * 4 + c]), fraction, 0.005) << i;
    }
    EXPECT_GT(partial, 150);
}

TEST_F(SupersamplingGLTest, DepthNeverBlendsAcrossTheEdge) {
    SquareScene s;
    constexpr int SAMPLES = 8;
    const render::FrameStats stats = s.render(render::Output::AovImage, SAMPLES, render::Aov::Depth);
    EXPECT_EQ(stats.samples, 1); // one frame, at the pattern's offset nearest the center
    const std::vector<float> depth = s.supersampler.readLinear();
    const auto pattern = render::subpixelPattern(SAMPLES);
    render::FrameSettings settings = s.settings(render::Output::AovImage);
    settings.aov = render::Aov::Depth;
    s.renderer.render(
        s.gpu,
        render::jitteredView(s.view, pattern[static_cast<std::size_t>(render::nearestToCenter(pattern))],
                             WIDTH, HEIGHT),
        s.noLights, settings);
    EXPECT_EQ(depth, s.renderer.readLinear());
    // Every pixel is the square's depth (2 m away) or the background's, nothing between.
    for (std::size_t i = 0; i < depth.size(); i += 4)
        EXPECT_TRUE(depth[i + 3] == 0.0f || std::abs(depth[i] - 2.0f) < 1e-5f) << depth[i];
    EXPECT_FALSE(render::aovBlendsAcrossSamples(render::Aov::Node));
    EXPECT_TRUE(render::aovBlendsAcrossSamples(render::Aov::Albedo));
}

} // namespace
} // namespace nacre::test
