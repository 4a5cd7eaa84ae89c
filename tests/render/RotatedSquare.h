#pragma once
// What the anti-aliasing GL tests (SupersamplingGLTest, FxaaGLTest) share: the exact-coverage
// reference scene, a white emissive square turned by an irrational angle on black
// (assets/antialiasing/rotated-square.gltf, docs/antialiasing.md), its corners projected to the image
// in double, and the error of an image's edge pixels against the square's exact coverage.

#include "common/RotatedSquare.h"
#include "common/SceneLoading.h"
#include "math/PolygonCoverage.h"
#include "render/Supersampler.h"
#include "support/GlContext.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

namespace nacre::test::square {

inline constexpr int WIDTH = 160, HEIGHT = 90;

struct SquareScene {
    app::LoadedScene loaded = app::loadScene(
        std::filesystem::path(NACRE_SOURCE_DIR) / "assets/antialiasing/rotated-square.gltf", std::nullopt);
    render::GpuScene gpu{loaded.scene, loaded.flat};
    render::CameraView view = render::defaultCamera(loaded.scene, loaded.flat,
                                                    static_cast<float>(WIDTH) / static_cast<float>(HEIGHT));
    render::LightSet noLights;
    render::Renderer renderer{gl::defaultShaderRoot()};
    render::Supersampler supersampler{gl::defaultShaderRoot()};

    // The square's corners in image coordinates, projected in double (the asset lists them in order).
    std::vector<glm::dvec2> imageSquare() const {
        return app::rotatedSquareInImage(loaded, view, WIDTH, HEIGHT);
    }
    render::FrameSettings settings(render::Output output) const {
        render::FrameSettings s;
        s.width = WIDTH;
        s.height = HEIGHT;
        s.output = output;
        s.tonemap = render::Tonemap::None; // display values are then the radiance, clamped
        return s;
    }
    render::FrameStats render(render::Output output, int samples, render::Aov aov = render::Aov::Position) {
        render::FrameSettings s = settings(output);
        s.aov = aov;
        return supersampler.render(renderer, gpu, view, noLights, s, nullptr, samples);
    }
};

struct EdgeError {
    double mean = 0.0, max = 0.0;
    int pixels = 0;
};

// Over the pixels the square's edge crosses (0 < coverage < 1): |value - coverage|.
inline EdgeError edgeError(const std::vector<float>& rgba, const std::vector<double>& coverage) {
    EdgeError e;
    for (std::size_t i = 0; i < coverage.size(); ++i) {
        if (coverage[i] <= 0.0 || coverage[i] >= 1.0) continue;
        const double error = std::abs(static_cast<double>(rgba[i * 4]) - coverage[i]);
        e.mean += error;
        e.max = std::max(e.max, error);
        ++e.pixels;
    }
    e.mean /= std::max(1, e.pixels);
    return e;
}

} // namespace nacre::test::square
