#pragma once
// What the layered-material GL tests (Clearcoat, Sheen, Anisotropy, IridescenceGLTest) share: one
// object under one point light, seen head on by the test scene's orthographic camera, rendered on a
// path and read back as radiance and as the G-buffer's own channels (AOVs), which each test's CPU twin
// shades again pixel by pixel; and the environment check, deferred against forward.

#include "render/FrameSettings.h"
#include "render/GpuEnvironment.h"
#include "scene/Scene.h"
#include "shading/MaterialInputs.h"

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace nacre::test::twin {

inline constexpr int SIZE = 128;

// The test sphere (uvSphere(1, 192, 96)) with tangents around its axis (+Y), w = 1: what
// KHR_materials_anisotropy's direction is taken from.
scene::Primitive tangentSphere();

// One frame: the radiance of `path` and the deferred G-buffer's channels, each an RGBA float image.
struct Frame {
    std::vector<float> radiance;
    std::map<render::Aov, std::vector<float>> aovs;
    glm::vec3 at(render::Aov aov, std::size_t pixel) const;
    glm::vec3 radianceAt(std::size_t pixel) const;
    bool covered(std::size_t pixel) const; // the position AOV's alpha: a surface was drawn
};

// `shape` with `material` under the point light; always Position, Normal, Albedo, Roughness and
// Metallic, and the `extra` channels.
Frame renderFrame(const scene::Primitive& shape, const scene::Material& material, render::RenderPath path,
                  const render::GpuEnvironment* environment = nullptr,
                  render::LightCulling culling = render::LightCulling::Auto,
                  const std::vector<render::Aov>& extra = {});

// The lighting pass's inputs at a covered pixel, from the frame's AOVs: the material, normal and view,
// and the point light's direction and irradiance (inverse square).
struct PixelInputs {
    shading::MaterialInputs material;
    glm::vec3 n, v, l;
    float irradiance;
};
PixelInputs pixelInputs(const Frame& frame, std::size_t pixel);

// The largest |GPU - twin| relative to the twin's largest channel (floor 1e-3) over the covered pixels.
struct Comparison {
    int covered = 0;
    double maxRelative = 0.0;
};
Comparison compareToTwin(const Frame& frame, const std::function<glm::vec3(std::size_t)>& twin);

// A sky band over a dim ground (64 x 32), prefiltered without the cache, no background.
std::unique_ptr<render::GpuEnvironment> skyBandEnvironment();

// Over three frames under an environment (deferred and forward with the layer, deferred without it):
// the largest deferred-forward difference and the layer's largest effect, both relative to the
// deferred frame's peak channel.
struct EnvironmentAgreement {
    double deferredVsForward = 0.0, layerEffect = 0.0;
};
EnvironmentAgreement compareUnderEnvironment(const Frame& deferred, const Frame& forward,
                                             const Frame& without);

} // namespace nacre::test::twin
