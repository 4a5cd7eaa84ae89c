// nacre-shot: render a glTF scene headless to a PNG (display-referred) or an EXR (linear radiance,
// or one G-buffer channel). Exit status: 0 ok, 1 internal error, 2 bad input, 3 no GL context.

#include "common/ExitStatus.h"
#include "common/FrameReport.h"
#include "common/Options.h"
#include "common/SceneLoading.h"
#include "common/ScenePick.h"
#include "gl/Context.h"
#include "gl/DebugOutput.h"
#include "image/Image.h"
#include "render/Renderer.h"
#include "scene/Gltf.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace {

using nacre::app::EXIT_BAD_INPUT, nacre::app::EXIT_INTERNAL, nacre::app::EXIT_NO_CONTEXT, nacre::app::EXIT_OK;

double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Throws std::out_of_range naming the file when it lacks the camera --camera asks for.
nacre::render::CameraView chooseCamera(const nacre::app::ShotOptions& options,
                                       const nacre::app::LoadedScene& loaded, float aspect) {
    using namespace nacre;
    if (!options.cameraIndex) return render::defaultCamera(loaded.scene, loaded.flat, aspect);
    try {
        return render::cameraFromScene(loaded.scene, loaded.flat, *options.cameraIndex, aspect);
    } catch (const std::out_of_range& error) {
        throw std::out_of_range(options.scene.string() + ": " + error.what());
    }
}

// --pick X,Y: the nearest surface under the pixel's center, along the ray of the frame's camera
// (app::ScenePicker, shared with nacre-view), as one JSON object.
std::string pickJson(const nacre::app::LoadedScene& loaded, const nacre::render::GpuScene& gpuScene,
                     const nacre::render::CameraView& view, const nacre::app::ShotOptions& options) {
    using namespace nacre;
    using Json = nlohmann::ordered_json;
    const auto vec = [](const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); };
    const app::ScenePicker picker(loaded, gpuScene);
    const auto [x, y] = *options.pick;
    const app::PickResult picked = picker.pick(view, options.width, options.height, x, y);
    const spatial::Ray& ray = picked.ray;
    const spatial::RayHit& hit = picked.hit;

    Json out;
    out["scene"] = options.scene.string();
    out["pixel"] = {x, y};
    out["size"] = {options.width, options.height};
    out["ray"] = {{"origin", vec(ray.origin)},
                  {"direction", vec(ray.direction)},
                  {"t_min", ray.tMin},
                  {"t_max", std::isfinite(ray.tMax) ? Json(ray.tMax) : Json("inf")}};
    out["hit"] = static_cast<bool>(hit);
    if (!hit) {
        out["message"] = "nothing under pixel " + std::to_string(x) + "," + std::to_string(y);
        return out.dump(2);
    }
    out["object"] = hit.object;
    out["node"] = {{"index", picked.node}, {"name", picked.nodeName}};
    out["mesh"] = {{"index", picked.mesh}, {"name", picked.meshName}, {"primitive", picked.primitive}};
    out["material"] = {{"index", picked.material},
                       {"name", picked.materialName},
                       {"double_sided", picked.materialData->doubleSided}};
    out["triangle"] = hit.triangle;
    out["barycentric"] = vec(glm::dvec3(hit.barycentric));
    out["front_face"] = hit.frontFace;
    out["distance"] = hit.distance;
    out["position"] = vec(picked.position);
    out["normal"] = vec(picked.normal);
    out["geometric_normal"] = vec(picked.geometricNormal);
    return out.dump(2);
}

int run(const nacre::app::ShotOptions& options) {
    using namespace nacre;
    app::LoadedScene loaded = app::loadScene(options.scene, options.sceneIndex, options.maxTriangles);
    for (const auto& warning : loaded.warnings) std::cerr << "nacre-shot: warning: " << warning << "\n";

    // The camera is chosen before the GL context is made: a --camera the file lacks is bad input
    // (exit 2) whether or not a context could be made.
    const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
    const render::CameraView view = chooseCamera(options, loaded, aspect);

    // The environment map is read before the context too: an unreadable map is bad input.
    const std::optional<environment::EnvironmentMap> environmentMap =
        app::loadEnvironment(options.environment, "nacre-shot");

    auto start = std::chrono::steady_clock::now();
    auto context = gl::createHeadlessContext({options.backend, true});
    gl::DebugOutput debug(true);
    const double contextMs = msSince(start);

    start = std::chrono::steady_clock::now();
    render::GpuScene gpuScene(loaded.scene, loaded.flat, {options.anisotropy});
    glFinish();
    const double uploadMs = msSince(start);

    if (options.pick) {
        std::cout << pickJson(loaded, gpuScene, view, options) << "\n";
        if (options.output.empty()) return EXIT_OK;
    }

    render::LightSet lights = render::lightsFromScene(loaded.scene, loaded.flat, view);
    if (app::addDefaultLight(lights, view, options.defaultLight, environmentMap.has_value()))
        std::cerr << "nacre-shot: the scene has no lights: added one directional light (--no-default-light: "
                     "none)\n";

    render::FrameSettings settings = app::frameSettingsFrom(options);
    const bool exr = options.output.extension() == ".exr";
    settings.output = options.aov ? render::Output::AovImage
                      : exr       ? render::Output::Radiance
                                  : render::Output::Display;
    if (options.aov) settings.aov = *options.aov;

    std::unique_ptr<render::GpuEnvironment> gpuEnvironment;
    if (environmentMap) {
        render::EnvironmentSettings environmentSettings = options.environmentSettings;
        environmentSettings.sceneMinimumRoughness = gpuScene.minimumRoughness();
        gpuEnvironment = std::make_unique<render::GpuEnvironment>(*environmentMap, environmentSettings,
                                                                  gl::defaultShaderRoot());
        app::warnIfCacheNotWritten(gpuEnvironment->stats(), "nacre-shot");
    }

    render::Renderer renderer(gl::defaultShaderRoot());
    std::vector<render::FrameStats> frames;
    if (options.repeat > 0)
        renderer.render(gpuScene, view, lights, settings,
                        gpuEnvironment.get()); // warm-up: compiles, first-use costs
    const int count = options.repeat > 0 ? options.repeat : 1;
    for (int i = 0; i < count; ++i)
        frames.push_back(renderer.render(gpuScene, view, lights, settings, gpuEnvironment.get()));

    const auto errors = debug.takeErrors();
    for (const auto& error : errors) std::cerr << "nacre-shot: " << error << "\n";

    if (settings.output == render::Output::Display) {
        const auto pixels = renderer.readDisplay();
        image::writePng8(options.output, options.width, options.height, 4, pixels.data());
    } else {
        image::ImageF linear{options.width, options.height, 4, renderer.readLinear()};
        image::writeExrFloat(options.output, linear);
    }

    if (options.json) {
        app::ReportContext report;
        report.scene = options.scene.string();
        report.backend = context->description();
        report.renderer = context->renderer();
        report.width = options.width;
        report.height = options.height;
        report.textureBytes = gpuScene.textureBytes();
        report.bufferBytes = gpuScene.bufferBytes();
        report.gbufferBytes = renderer.gbufferBytes();
        if (gpuEnvironment) {
            const render::EnvironmentStats& stats = gpuEnvironment->stats();
            app::EnvironmentReport environment;
            environment.file = options.environment.string();
            environment.width = environmentMap->width;
            environment.height = environmentMap->height;
            environment.shOrder = gpuEnvironment->settings().shOrder;
            environment.window = shading::shWindowName(stats.window.type);
            environment.windowWidth = stats.window.type == shading::ShWindowType::None
                                          ? 0.0
                                          : stats.window.effectiveWidth(environment.shOrder);
            environment.preprocessMs = stats.preprocessMs;
            environment.shFromCache = stats.shFromCache;
            environment.cubeFromCache = stats.cubeFromCache;
            environment.cubeSize = stats.cubeSize;
            environment.cubeLevels = stats.cubeLevels;
            environment.sanitizedTexels = stats.sanitizedTexels;
            environment.gpuBytes = stats.gpuBytes;
            environment.specularFromSh = stats.specularFromSh;
            environment.specularShThreshold = stats.specularShThreshold;
            environment.sceneMinimumRoughness = gpuScene.minimumRoughness();
            report.environment = environment;
        }
        std::cout << app::frameReportJson(report, {loaded.loadMs, loaded.prepareMs, contextMs, uploadMs},
                                          frames)
                  << "\n";
    } else {
        std::cerr << "nacre-shot: wrote " << options.output.string() << "\n";
    }
    return errors.empty() ? EXIT_OK : EXIT_INTERNAL;
}

} // namespace

int main(int argc, char** argv) {
    using namespace nacre;
    app::ShotOptions options;
    try {
        options = app::parseShotOptions(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const app::UsageError& error) {
        std::cerr << "nacre-shot: " << error.what() << "\n" << app::shotUsage();
        return EXIT_BAD_INPUT;
    }
    if (options.help) {
        std::cout << app::shotUsage();
        return EXIT_OK;
    }
    try {
        return run(options);
    } catch (...) {
        return app::exitStatusForCurrentException("nacre-shot");
    }
}
