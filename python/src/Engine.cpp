#include "Engine.h"

#include "common/Options.h"
#include "gl/ShaderSource.h"
#include "math/Projection.h"
#include "render/PassTimer.h"
#include "render/ReadBack.h"
#include "scene/Animation.h"
#include "scene/MaterialVariants.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nacre::python {
namespace {

// What one view's frames are: the outputs grouped by the frame that gives them (one G-buffer pass
// for color, radiance and every AOV but light-count, which is a lighting frame of its own).
struct FramePlanForOutputs {
    bool display = false, radiance = false, lightCount = false;
    std::vector<render::Aov> aovs; // in the request's order, each once
};

FramePlanForOutputs groupOutputs(const std::vector<OutputKind>& kinds) {
    FramePlanForOutputs plan;
    for (const OutputKind& kind : kinds) {
        switch (kind.source) {
        case OutputSource::Display:
            plan.display = true;
            break;
        case OutputSource::Radiance:
            plan.radiance = true;
            break;
        case OutputSource::LightCount:
            plan.lightCount = true;
            break;
        case OutputSource::Aov:
            if (std::find(plan.aovs.begin(), plan.aovs.end(), kind.aov) == plan.aovs.end())
                plan.aovs.push_back(kind.aov);
            break;
        }
    }
    return plan;
}

std::uint32_t aovBits(const std::vector<render::Aov>& aovs, std::size_t from) {
    std::uint32_t bits = 0;
    for (std::size_t i = from; i < aovs.size(); ++i) bits |= render::aovBit(aovs[i]);
    return bits;
}

} // namespace

std::shared_ptr<Engine> Engine::create(const EngineSettings& settings) {
    if (settings.width < 1 || settings.height < 1 || settings.width > 16384 || settings.height > 16384)
        throw std::invalid_argument("width and height must be in [1, 16384], got " +
                                    std::to_string(settings.width) + "x" + std::to_string(settings.height));
    return std::shared_ptr<Engine>(new Engine(settings));
}

Engine::Engine(const EngineSettings& settings)
    : settings_(settings), thread_(std::make_unique<RenderThread>()) {
    if (settings_.shaderRoot.empty()) settings_.shaderRoot = gl::defaultShaderRoot();
    thread_->run([this] {
        context_ = gl::createHeadlessContext({settings_.backend, true});
        debug_ = std::make_unique<gl::DebugOutput>(true);
        renderer_ = std::make_unique<render::Renderer>(settings_.shaderRoot);
        supersampler_ = std::make_unique<render::Supersampler>(settings_.shaderRoot);
        backend_ = context_->description();
        glRenderer_ = context_->renderer();
    });
}

Engine::~Engine() {
    thread_->run([this] {
        supersampler_.reset();
        renderer_.reset();
        debug_.reset();
        context_.reset();
    });
}

std::shared_ptr<LoadedFile> Engine::load(const LoadRequest& request) {
    // The CPU work on the caller's thread: parse, decode, prepare, check the limits, read the map.
    auto file = std::make_unique<LoadedFile>();
    file->file = request.file;
    file->loaded = app::loadScene(request.file, request.sceneIndex, request.maxTriangles, request.limits);
    app::checkGpuBytes(request.file, file->loaded.scene, request.maxGpuBytes);
    file->warnings = file->loaded.warnings;
    if (!request.variant.empty())
        scene::selectMaterialVariant(file->loaded.scene,
                                     scene::findMaterialVariant(file->loaded.scene, request.variant));
    file->rest = file->loaded.flat;
    file->restNodes = file->loaded.scene.nodes;
    file->environmentMap =
        app::loadEnvironment(request.environment, request.limits.maxImagePixels, "nacre (Python)");
    // The upload on the render thread; the deleter brings the file back to it to free its GL objects.
    LoadedFile* raw = file.get();
    thread_->run([&] {
        raw->gpu = std::make_unique<render::GpuScene>(raw->loaded.scene, raw->loaded.flat,
                                                      render::TextureSettings{request.anisotropy});
        if (raw->environmentMap) {
            render::EnvironmentSettings environment = request.environmentSettings;
            environment.sceneMinimumRoughness = raw->gpu->minimumRoughness();
            raw->environment = std::make_unique<render::GpuEnvironment>(*raw->environmentMap, environment,
                                                                        settings_.shaderRoot);
            const auto& unwritable = raw->environment->stats().cacheNotWritten;
            if (!unwritable.empty())
                raw->warnings.push_back("cannot write the environment cache in " + unwritable.string());
        }
    });
    std::shared_ptr<Engine> self = shared_from_this();
    return std::shared_ptr<LoadedFile>(
        file.release(), [self](LoadedFile* loaded) { self->thread_->run([loaded] { delete loaded; }); });
}

void Engine::poseAt(LoadedFile& file, const FrameRequest& request) {
    // Posed once for as many calls as ask for the same pose (a batch of views at one time).
    if (request.time == file.posedTime && (!request.time || request.animation == file.posedAnimation)) return;
    scene::Scene& scene = file.loaded.scene;
    scene::AnimationSelection selection;
    if (request.time) {
        try { // before anything changes: a bad name leaves the pose as it was
            selection = scene::parseAnimationSelection(scene, request.animation);
        } catch (const std::invalid_argument& error) {
            throw std::out_of_range(std::string("animation: ") + error.what()); // bad input
        }
    }
    scene.nodes = file.restNodes;
    if (request.time) scene::applyAnimations(scene, selection, *request.time);
    file.loaded.flat = scene::flatten(scene, file.loaded.flat.sceneIndex);
    thread_->run([&] { file.gpu->setPose(file.loaded.flat); });
    file.posedTime = request.time;
    file.posedAnimation = request.animation;
}

render::CameraView Engine::cameraFor(const LoadedFile& file, const ViewRequest& view) const {
    const float aspect = static_cast<float>(settings_.width) / static_cast<float>(settings_.height);
    const scene::FlatScene& flat = file.loaded.flat;
    const int given = (view.cameraIndex ? 1 : 0) + (view.pose ? 1 : 0) + (view.intrinsics ? 1 : 0);
    if (given > 1) throw std::invalid_argument("give one of camera, pose or intrinsics, not several");
    if (view.intrinsics.has_value() != view.worldToCameraCv.has_value())
        throw std::invalid_argument("OpenCV intrinsics need their extrinsics (cv_pose), and the other way");
    if (view.cameraIndex) {
        try {
            return render::cameraFromScene(file.loaded.scene, flat, *view.cameraIndex, aspect);
        } catch (const std::out_of_range& error) {
            throw std::out_of_range(file.file.string() + ": " + error.what());
        }
    }
    const auto nearFor = [&](const glm::dvec3& eye) {
        if (view.znear) {
            if (!(*view.znear > 0.0f) || !std::isfinite(*view.znear))
                throw std::invalid_argument("znear must be positive and finite");
            return *view.znear;
        }
        return render::nearPlaneFor(eye, file.rest.boundsMin, file.rest.boundsMax);
    };
    if (view.zfar && view.znear && !(*view.zfar > *view.znear))
        throw std::invalid_argument("zfar must be greater than znear");
    if (view.pose) {
        if (!(view.yfov > 0.0 && view.yfov < 3.14159))
            throw std::invalid_argument("yfov must be in (0, pi) radians");
        const float near = nearFor(glm::dvec3((*view.pose)[3]));
        return render::cameraFromPose(
            *view.pose, math::perspectiveReversedZ(static_cast<float>(view.yfov), aspect, near, view.zfar),
            near, view.zfar);
    }
    if (view.intrinsics) {
        const glm::dmat4 cameraToWorld = glm::inverse(*view.worldToCameraCv);
        const float near = nearFor(glm::dvec3(cameraToWorld[3]));
        const Intrinsics& k = *view.intrinsics;
        return render::cameraFromOpenCv(*view.worldToCameraCv, k.fx, k.fy, k.cx, k.cy, settings_.width,
                                        settings_.height, near, view.zfar);
    }
    // nacre-shot's default: the scene's first camera, else one framing the rest pose.
    return flat.cameras.empty()
               ? render::cameraFramingBounds(file.rest.boundsMin, file.rest.boundsMax, aspect)
               : render::defaultCamera(file.loaded.scene, flat, aspect);
}

std::vector<OutputArray> Engine::render(LoadedFile& file, const std::vector<ViewRequest>& views,
                                        const FrameRequest& request) {
    // All of it on the render thread, the pose and the cameras too: two Python threads rendering one
    // scene at two times must not pose it at once.
    return thread_->run([&] { return renderOnThread(file, views, request); });
}

std::vector<render::FrameStats> Engine::lastStats() const {
    return thread_->run([this] { return lastStats_; });
}

double Engine::lastRenderMs() const {
    return thread_->run([this] { return lastRenderMs_; });
}

std::vector<OutputArray> Engine::renderOnThread(LoadedFile& file, const std::vector<ViewRequest>& views,
                                                const FrameRequest& request) {
    const double start = render::nowMs();
    if (views.empty()) throw std::invalid_argument("no view to render");
    if (request.outputs.empty()) throw std::invalid_argument("no output asked for");
    std::vector<OutputArray> arrays;
    std::vector<OutputKind> kinds;
    for (const std::string& name : request.outputs) {
        const std::optional<OutputKind> kind = outputKind(name);
        if (!kind) {
            std::string known;
            for (const std::string& n : outputNames()) known += (known.empty() ? "" : ", ") + n;
            throw std::invalid_argument("unknown output \"" + name + "\" (outputs: " + known + ")");
        }
        kinds.push_back(*kind);
        OutputArray array;
        array.kind = *kind;
        array.views = static_cast<int>(views.size());
        array.width = settings_.width;
        array.height = settings_.height;
        const std::size_t elements = views.size() * array.viewElements();
        if (kind->type == ElementType::UInt8) array.u8.allocate(elements);
        if (kind->type == ElementType::Float32) array.f32.allocate(elements);
        if (kind->type == ElementType::Int32) array.i32.allocate(elements);
        arrays.push_back(std::move(array));
    }
    const FramePlanForOutputs grouped = groupOutputs(kinds);
    poseAt(file, request);

    // Every camera first: a bad view is refused before any frame.
    std::vector<render::CameraView> cameras;
    for (const ViewRequest& view : views) cameras.push_back(cameraFor(file, view));

    // The frame nacre-shot renders for the same options (app::frameSettingsFrom, its one place).
    app::ShotOptions shot;
    shot.width = settings_.width;
    shot.height = settings_.height;
    shot.exposureEv = request.exposureEv;
    shot.tonemap = request.tonemap;
    shot.lightCulling = request.lightCulling;
    shot.specularAa = request.specularAa;
    shot.path = request.path;
    const render::FrameSettings base = app::frameSettingsFrom(shot);

    thread_->run([&] {
        for (std::size_t v = 0; v < cameras.size(); ++v) {
            const render::CameraView& camera = cameras[v];
            render::LightSet lights;
            if (request.sceneLights)
                lights = render::lightsFromScene(file.loaded.scene, file.loaded.flat, camera);
            for (const LightRequest& light : request.lights)
                lights.lights.push_back(render::gpuLightFrom(light.light, light.world, camera));
            app::addDefaultLight(lights, camera, request.defaultLight, file.environment != nullptr);
            std::vector<render::FrameStats> stats;
            const auto frame = [&](const render::FrameSettings& settings) {
                stats.push_back(
                    renderer_->render(*file.gpu, camera, lights, settings, file.environment.get()));
            };
            const auto outputsOf = [&](OutputSource source, render::Aov aov) {
                std::vector<OutputArray*> found;
                for (OutputArray& array : arrays)
                    if (array.kind.source == source && (source != OutputSource::Aov || array.kind.aov == aov))
                        found.push_back(&array);
                return found;
            };
            const auto at = [&](const OutputArray& array) { return v * array.viewElements(); };
            // The display, the radiance and the kept AOVs are read straight into their arrays; an AOV
            // frame's own image and the light count come back as RGBA, converted by storeView.
            std::size_t keptFrom = 0; // grouped.aovs[keptFrom...] are the frame's kept AOVs
            const bool deferred = request.path == render::RenderPath::Deferred;
            const bool supersampled = request.samples > 1 && (grouped.display || grouped.radiance);
            if (supersampled) {
                // Each supersampled image on its own (display and radiance average in their own values).
                render::FrameSettings settings = base;
                if (grouped.display) {
                    settings.output = render::Output::Display;
                    stats.push_back(supersampler_->render(*renderer_, *file.gpu, camera, lights, settings,
                                                          file.environment.get(), request.samples));
                    for (OutputArray* array : outputsOf(OutputSource::Display, {}))
                        supersampler_->readDisplayInto(array->u8.data.get() + at(*array));
                }
                if (grouped.radiance) {
                    settings.output = render::Output::Radiance;
                    stats.push_back(supersampler_->render(*renderer_, *file.gpu, camera, lights, settings,
                                                          file.environment.get(), request.samples));
                    for (OutputArray* array : outputsOf(OutputSource::Radiance, {}))
                        supersampler_->readLinearInto(array->f32.data.get() + at(*array));
                }
            } else if (grouped.display || grouped.radiance) {
                render::FrameSettings settings = base;
                settings.output = grouped.display ? render::Output::Display : render::Output::Radiance;
                settings.keepRadiance = grouped.display && grouped.radiance;
                if (deferred) settings.keptAovs = aovBits(grouped.aovs, 0);
                frame(settings);
                for (OutputArray* array : outputsOf(OutputSource::Display, {}))
                    renderer_->readDisplayInto(array->u8.data.get() + at(*array));
                for (OutputArray* array : outputsOf(OutputSource::Radiance, {}))
                    renderer_->readLinearInto(array->f32.data.get() + at(*array));
            }
            if (!grouped.aovs.empty() &&
                (supersampled || !(deferred && (grouped.display || grouped.radiance)))) {
                // An AOV frame of the first, keeping the others (AOVs always come from the G-buffer).
                render::FrameSettings settings = base;
                settings.output = render::Output::AovImage;
                settings.aov = grouped.aovs.front();
                settings.keptAovs = aovBits(grouped.aovs, 1);
                frame(settings);
                const std::vector<float> image = renderer_->readLinear();
                for (OutputArray* array : outputsOf(OutputSource::Aov, grouped.aovs.front()))
                    storeView(*array, static_cast<int>(v), nullptr, &image, 4);
                keptFrom = 1;
            }
            for (std::size_t a = keptFrom; a < grouped.aovs.size(); ++a) {
                for (OutputArray* array : outputsOf(OutputSource::Aov, grouped.aovs[a])) {
                    if (array->kind.type == ElementType::Int32) { // floats first, then the integers
                        const std::vector<float> ids = renderer_->renderKeptAov(grouped.aovs[a], 1);
                        storeView(*array, static_cast<int>(v), nullptr, &ids, 1);
                        continue;
                    }
                    float* values = array->f32.data.get() + at(*array);
                    renderer_->renderKeptAovInto(grouped.aovs[a], array->kind.channels, values);
                    if (grouped.aovs[a] == render::Aov::Depth)
                        backgroundDepthToInfinity(values, array->viewElements());
                }
            }
            if (grouped.lightCount) {
                render::FrameSettings settings = base;
                settings.output = render::Output::AovImage;
                settings.aov = render::Aov::LightCount;
                frame(settings);
                const std::vector<float> counts = renderer_->readLinear();
                for (OutputArray* array : outputsOf(OutputSource::LightCount, {}))
                    storeView(*array, static_cast<int>(v), nullptr, &counts, 4);
            }
            const auto errors = debug_->takeErrors();
            if (!errors.empty()) throw std::runtime_error("GL error: " + errors.front());
            lastStats_ = std::move(stats);
        }
    });
    lastRenderMs_ = render::nowMs() - start;
    return arrays;
}

} // namespace nacre::python
