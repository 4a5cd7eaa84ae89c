#include "MaterialTwinFrame.h"

#include "environment/EnvironmentMap.h"
#include "gl/ShaderSource.h"
#include "render/Renderer.h"
#include "shading/Lights.h"
#include "support/Shapes.h"

#include <algorithm>
#include <cmath>

namespace nacre::test::twin {
namespace {

glm::dmat4 lightWorld() {
    glm::dmat4 world(1.0);
    world[3] = glm::dvec4(1.2, 1.4, 2.6, 1.0);
    return world;
}

scene::Light pointLight() {
    scene::Light point;
    point.type = scene::Light::Type::Point;
    point.intensity = 30.0f;
    return point;
}

glm::vec3 texel(const std::vector<float>& image, std::size_t pixel) {
    return {image[pixel * 4], image[pixel * 4 + 1], image[pixel * 4 + 2]};
}

} // namespace

scene::Primitive tangentSphere() {
    scene::Primitive sphere = uvSphere(1.0f, 192, 96);
    for (const glm::vec3& n : sphere.normals) {
        const glm::vec3 around(-n.z, 0.0f, n.x);
        const float length = glm::length(around);
        sphere.tangents.push_back(length > 1e-6f ? glm::vec4(around / length, 1.0f) : glm::vec4(1, 0, 0, 1));
    }
    return sphere;
}

glm::vec3 Frame::at(render::Aov aov, std::size_t pixel) const {
    return texel(aovs.at(aov), pixel);
}

glm::vec3 Frame::radianceAt(std::size_t pixel) const {
    return texel(radiance, pixel);
}

bool Frame::covered(std::size_t pixel) const {
    return aovs.at(render::Aov::Position)[pixel * 4 + 3] != 0.0f;
}

Frame renderFrame(const scene::Primitive& shape, const scene::Material& material, render::RenderPath path,
                  const render::GpuEnvironment* environment, render::LightCulling culling,
                  const std::vector<render::Aov>& extra) {
    scene::Scene scene = singleObjectScene(shape, material, 1.25f);
    addLight(scene, pointLight(), lightWorld());
    const scene::FlatScene flat = scene::flatten(scene, 0);
    render::GpuScene gpu(scene, flat);
    const render::CameraView view = render::cameraFromScene(scene, flat, 0, 1.0f);
    const render::LightSet lights = render::lightsFromScene(scene, flat, view);
    render::Renderer renderer(gl::defaultShaderRoot());
    render::FrameSettings settings;
    settings.width = settings.height = SIZE;
    settings.output = render::Output::Radiance;
    settings.path = path;
    settings.lightCulling = culling;
    Frame frame;
    renderer.render(gpu, view, lights, settings, environment);
    frame.radiance = renderer.readLinear();
    settings.path = render::RenderPath::Deferred;
    settings.output = render::Output::AovImage;
    std::vector<render::Aov> channels = {render::Aov::Position, render::Aov::Normal, render::Aov::Albedo,
                                         render::Aov::Roughness, render::Aov::Metallic};
    channels.insert(channels.end(), extra.begin(), extra.end());
    for (const render::Aov aov : channels) {
        settings.aov = aov;
        renderer.render(gpu, view, lights, settings, environment);
        frame.aovs[aov] = renderer.readLinear();
    }
    return frame;
}

PixelInputs pixelInputs(const Frame& frame, std::size_t pixel) {
    PixelInputs in;
    in.material.baseColor = frame.at(render::Aov::Albedo, pixel);
    in.material.perceptualRoughness = frame.at(render::Aov::Roughness, pixel).x;
    in.material.metallic = frame.at(render::Aov::Metallic, pixel).x;
    in.n = frame.at(render::Aov::Normal, pixel);
    in.v = glm::vec3(0.0f, 0.0f, 1.0f); // the test scene's camera is orthographic, looking down -Z
    const glm::vec3 toLight = glm::vec3(lightWorld()[3]) - frame.at(render::Aov::Position, pixel);
    const float distance = glm::length(toLight);
    in.l = toLight / distance;
    in.irradiance = pointLight().intensity * shading::inverseSquareAttenuation(distance, 0.0f);
    return in;
}

Comparison compareToTwin(const Frame& frame, const std::function<glm::vec3(std::size_t)>& twin) {
    Comparison r;
    for (std::size_t p = 0; p < std::size_t(SIZE) * SIZE; ++p) {
        if (!frame.covered(p)) continue;
        ++r.covered;
        const glm::vec3 gpu = frame.radianceAt(p), cpu = twin(p);
        const float scale = std::max({cpu.x, cpu.y, cpu.z, 1e-3f});
        const glm::vec3 d = glm::abs(gpu - cpu) / scale;
        r.maxRelative = std::max(r.maxRelative, double(std::max({d.x, d.y, d.z})));
    }
    return r;
}

std::unique_ptr<render::GpuEnvironment> skyBandEnvironment() {
    std::vector<glm::vec3> texels;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) texels.push_back(glm::vec3(0.2f) + glm::vec3(y < 8 ? 4.0f : 0.0f));
    const auto map = environment::environmentFromTexels(64, 32, std::move(texels), "sky band");
    render::EnvironmentSettings settings;
    settings.useCache = false;
    settings.background = render::EnvironmentBackground::None;
    return std::make_unique<render::GpuEnvironment>(map, settings, gl::defaultShaderRoot());
}

EnvironmentAgreement compareUnderEnvironment(const Frame& deferred, const Frame& forward,
                                             const Frame& without) {
    double peak = 0.0;
    for (std::size_t i = 0; i < deferred.radiance.size(); ++i)
        if (i % 4 != 3) peak = std::max(peak, double(deferred.radiance[i]));
    EnvironmentAgreement r;
    for (std::size_t i = 0; i < deferred.radiance.size(); ++i) {
        if (i % 4 == 3) continue;
        r.deferredVsForward = std::max(r.deferredVsForward,
                                       std::abs(double(deferred.radiance[i]) - forward.radiance[i]) / peak);
        r.layerEffect =
            std::max(r.layerEffect, std::abs(double(deferred.radiance[i]) - without.radiance[i]) / peak);
    }
    return r;
}

} // namespace nacre::test::twin
