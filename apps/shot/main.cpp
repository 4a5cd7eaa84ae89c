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
#include "render/Supersampler.h"
#include "scene/Animation.h"
#include "scene/Gltf.h"
#include "scene/MaterialVariants.h"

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

// Throws std::out_of_range naming the file when it lacks the camera --camera asks for. A glTF camera
// is seen as posed (it may be animated); the framing camera frames the rest pose, so that a sequence
// keeps one framing and a --time shot frames like the sequence's frame of that time.
nacre::render::CameraView chooseCamera(const nacre::app::ShotOptions& options,
                                       const nacre::app::LoadedScene& loaded,
                                       const nacre::scene::FlatScene& rest, float aspect,
                                       double orbitDegrees) {
    using namespace nacre;
    if (!options.cameraIndex) {
        const render::CameraView view =
            loaded.flat.cameras.empty() ? render::cameraFramingBounds(rest.boundsMin, rest.boundsMax, aspect)
                                        : render::defaultCamera(loaded.scene, loaded.flat, aspect);
        if (orbitDegrees == 0.0) return view;
        const bool hasBounds = rest.boundsMin.x <= rest.boundsMax.x;
        return render::orbitCamera(
            view, hasBounds ? (rest.boundsMin + rest.boundsMax) * 0.5 : glm::dvec3(0.0), orbitDegrees);
    }
    try {
        return render::cameraFromScene(loaded.scene, loaded.flat, *options.cameraIndex, aspect);
    } catch (const std::out_of_range& error) {
        throw std::out_of_range(options.scene.string() + ": " + error.what());
    }
}

// The animations nacre-shot plays, and the pose they give the scene at a time.
class Poser {
  public:
    Poser(const nacre::app::ShotOptions& options, nacre::app::LoadedScene& loaded) : loaded_(loaded) {
        if (!options.time && !options.timeRange) return;
        try {
            selection_ = nacre::scene::parseAnimationSelection(loaded.scene, options.animation);
        } catch (const std::invalid_argument& error) {
            throw std::out_of_range(std::string("--animation: ") + error.what()); // bad input: exit 2
        }
        if (loaded.scene.animations.empty())
            std::cerr << "nacre-shot: warning: " << options.scene.string()
                      << " has no animation: every time shows the rest pose\n";
    }
    // The scene's nodes, and the flat scene, at `time`.
    void poseAt(double time) {
        nacre::scene::applyAnimations(loaded_.scene, selection_, time);
        loaded_.flat = nacre::scene::flatten(loaded_.scene, loaded_.flat.sceneIndex);
    }

  private:
    nacre::app::LoadedScene& loaded_;
    nacre::scene::AnimationSelection selection_;
};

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
    app::LoadedScene loaded =
        app::loadScene(options.scene, options.sceneIndex, options.maxTriangles, options.limits);
    app::checkGpuBytes(options.scene, loaded.scene, options.maxGpuBytes); // before any context or upload
    for (const auto& warning : loaded.warnings) std::cerr << "nacre-shot: warning: " << warning << "\n";
    // A variant the file lacks is bad input (LoadError: exit 2, the message lists the file's variants).
    if (!options.variant.empty())
        scene::selectMaterialVariant(loaded.scene, scene::findMaterialVariant(loaded.scene, options.variant));

    // The rest pose frames the default camera; --time poses the scene before anything else looks at it.
    const scene::FlatScene rest = loaded.flat;
    Poser poser(options, loaded);
    const std::vector<double> times =
        options.timeRange
            ? app::sequenceTimes(options.timeRange->first, options.timeRange->second, options.fps)
        : options.time ? std::vector<double>{*options.time}
                       : std::vector<double>{};
    if (!times.empty()) poser.poseAt(times.front());
    const auto orbitAt = [&](std::size_t frame) {
        if (!options.orbitDegrees) return 0.0;
        return options.timeRange
                   ? *options.orbitDegrees * static_cast<double>(frame) / static_cast<double>(times.size())
                   : *options.orbitDegrees;
    };

    // The camera is chosen before the GL context is made: a --camera the file lacks is bad input
    // (exit 2) whether or not a context could be made.
    const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
    render::CameraView view = chooseCamera(options, loaded, rest, aspect, orbitAt(0));

    // The environment map is read before the context too: an unreadable map is bad input.
    const std::optional<environment::EnvironmentMap> environmentMap =
        app::loadEnvironment(options.environment, options.limits.maxImagePixels, "nacre-shot");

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
    std::optional<render::PoseUpdate> lastPose;
    // A posed single frame measures what posing costs: its boxes set again and the BVH refitted.
    if (options.time && gpuScene.features().drawData) lastPose = gpuScene.setPose(loaded.flat);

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
    // Each image is shotSamples jittered frames of this renderer, averaged (docs/antialiasing.md).
    render::Supersampler supersampler(gl::defaultShaderRoot());
    const int samples = app::shotSamples(options);
    const auto renderImage = [&] {
        return supersampler.render(renderer, gpuScene, view, lights, settings, gpuEnvironment.get(), samples);
    };
    std::vector<render::FrameStats> frames;
    const auto writeOutput = [&](const std::filesystem::path& file) {
        if (settings.output == render::Output::Display) {
            const auto pixels = supersampler.readDisplay();
            image::writePng8(file, options.width, options.height, 4, pixels.data());
        } else {
            image::ImageF linear{options.width, options.height, 4, supersampler.readLinear()};
            image::writeExrFloat(file, linear);
        }
    };
    if (options.timeRange) {
        // One context, one upload: each frame poses the scene, refits the BVH and renders.
        const auto sequenceStart = std::chrono::steady_clock::now();
        double lastProgress = 0.0;
        for (std::size_t frame = 0; frame < times.size(); ++frame) {
            if (frame > 0) {
                poser.poseAt(times[frame]);
                lastPose = gpuScene.setPose(loaded.flat);
                view = chooseCamera(options, loaded, rest, aspect, orbitAt(frame));
                lights = render::lightsFromScene(loaded.scene, loaded.flat, view);
                app::addDefaultLight(lights, view, options.defaultLight, environmentMap.has_value());
            }
            frames.push_back(renderImage());
            writeOutput(app::sequenceFrameName(options.output, frame));
            const double elapsed = msSince(sequenceStart);
            if (elapsed > 1000.0 && elapsed - lastProgress > 1000.0) {
                lastProgress = elapsed;
                std::cerr << "nacre-shot: frame " << frame + 1 << " of " << times.size()
                          << " (t = " << times[frame] << " s), " << static_cast<int>(elapsed / 1000.0)
                          << " s\n";
            }
        }
    } else {
        if (options.repeat > 0) renderImage(); // warm-up: compiles, first-use costs
        const int count = options.repeat > 0 ? options.repeat : 1;
        for (int i = 0; i < count; ++i) frames.push_back(renderImage());
    }

    const auto errors = debug.takeErrors();
    for (const auto& error : errors) std::cerr << "nacre-shot: " << error << "\n";
    if (!options.timeRange) writeOutput(options.output);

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
        report.sampleBytes = supersampler.bytes();
        report.estimatedGpuBytes = app::estimatedGpuBytes(loaded.scene);
        report.peakMemoryBytes = app::peakMemoryBytes();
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
        report.materialVariants = loaded.scene.materialVariants;
        if (!options.variant.empty())
            report.materialVariant = loaded.scene.materialVariants[static_cast<std::size_t>(
                scene::findMaterialVariant(loaded.scene, options.variant))];
        if (!loaded.scene.animations.empty() || gpuScene.features().drawData) {
            app::MotionReport motion;
            for (const auto& animation : loaded.scene.animations)
                motion.animations.push_back({animation.name, animation.start(), animation.end()});
            motion.selection = options.animation;
            motion.times = times;
            motion.skins = loaded.scene.skins.size();
            for (const auto& drawable : gpuScene.drawables()) {
                motion.skinnedDrawables += drawable.skinMatrices.empty() ? 0 : 1;
                motion.morphedDrawables += drawable.morphWeights.empty() ? 0 : 1;
            }
            if (lastPose) {
                motion.measured = true;
                motion.boundsMs = lastPose->boundsMs;
                motion.refitMs = lastPose->refitMs;
                motion.rebuilt = lastPose->rebuilt;
            }
            report.motion = motion;
        }
        std::cout << app::frameReportJson(report, {loaded.loadMs, loaded.prepareMs, contextMs, uploadMs},
                                          frames)
                  << "\n";
    } else if (options.timeRange) {
        std::cerr << "nacre-shot: wrote " << times.size() << " frames, "
                  << app::sequenceFrameName(options.output, 0).string() << " to "
                  << app::sequenceFrameName(options.output, times.size() - 1).string() << "\n";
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
