#include "view/Viewer.h"

#include "gl/GL.h"
#include "gl/ShaderSource.h"
#include "image/Image.h"
#include "scene/MaterialVariants.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace nacre::view {

std::optional<int> viewFromName(const std::string& name) {
    for (std::size_t i = 0; i < VIEW_NAMES.size(); ++i)
        if (name == VIEW_NAMES[i]) return static_cast<int>(i);
    return std::nullopt;
}

Viewer::Viewer(ViewOptions options, gl::Window& window,
               std::optional<environment::EnvironmentMap> environmentMap)
    : options_(std::move(options)), window_(window), environmentMap_(std::move(environmentMap)),
      shaderRoot_(gl::defaultShaderRoot()), renderer_(std::make_unique<render::Renderer>(shaderRoot_)),
      overlay_(std::make_unique<render::CullingOverlay>(shaderRoot_)) {
    // As nacre-shot's frame (--forward: the G-buffer views still come from the G-buffer); the size
    // is the framebuffer's, set per frame.
    state_.settings = app::frameSettingsFrom(options_.shot);
    state_.environmentSettings = options_.shot.environmentSettings;
    if (options_.shot.aov) state_.view = 1 + static_cast<int>(*options_.shot.aov);
}

// ---- the scene ------------------------------------------------------------------------------------
void Viewer::dropped(const std::filesystem::path& file) {
    std::cerr << "nacre-view: dropped " << file.string() << "\n";
    load(file);
}

std::optional<std::string> Viewer::load(const std::filesystem::path& file) {
    try {
        adopt(file, app::loadScene(file, options_.shot.sceneIndex, options_.shot.maxTriangles,
                                   options_.shot.limits));
    } catch (const std::exception& error) {
        error_ = error.what();
        std::cerr << "nacre-view: " << error_ << "\n";
        touched();
        return error_;
    }
    return std::nullopt;
}

namespace {
// The selection --animation names; a dropped scene that lacks it plays all of its animations (the
// command line's own scene was checked before the window opened).
scene::AnimationSelection startSelection(const scene::Scene& scene, const std::string& animation) {
    try {
        return scene::parseAnimationSelection(scene, animation);
    } catch (const std::invalid_argument& error) {
        std::cerr << "nacre-view: --animation: " << error.what() << ": playing all\n";
        return {};
    }
}

void flattenAgain(app::LoadedScene& loaded) {
    if (!loaded.scene.scenes.empty()) loaded.flat = scene::flatten(loaded.scene, loaded.flat.sceneIndex);
}
} // namespace

// The animation starts as --time says (paused at that time, as nacre-shot poses it), else playing from
// its start in the window, else (scripted mode) paused at the rest pose, nacre-shot's frame without
// --time, until the script sets a time, plays or selects an animation.
void Viewer::adopt(const std::filesystem::path& file, app::LoadedScene loaded) {
    for (const auto& warning : loaded.warnings) std::cerr << "nacre-view: warning: " << warning << "\n";
    auto next = std::make_unique<SceneState>();
    next->file = file;
    next->loaded = std::move(loaded);
    next->rest = next->loaded.flat;
    next->animation =
        AnimationPlayer(next->loaded.scene, startSelection(next->loaded.scene, options_.shot.animation));
    if (options_.shot.time)
        next->animation.setTime(*options_.shot.time);
    else if (options_.frames == 0)
        next->animation.play();
    if (!options_.shot.variant.empty() && !next->loaded.scene.materialVariants.empty()) {
        next->variant = scene::findMaterialVariant(next->loaded.scene, options_.shot.variant);
        scene::selectMaterialVariant(next->loaded.scene, next->variant);
    }
    // Posed before the upload, as nacre-shot poses the scene before it makes its GpuScene.
    if (next->animation.update()) flattenAgain(next->loaded);
    next->gpu = std::make_unique<render::GpuScene>(next->loaded.scene, next->loaded.flat,
                                                   render::TextureSettings{options_.shot.anisotropy});
    if (next->animation.posed()) next->gpu->setPose(next->loaded.flat); // as nacre-shot --time does
    next->lights = lightEditsOf(next->loaded);
    scene_ = std::move(next);
    lastTick_.reset();
    state_.cullingLock.reset(); // a frozen frustum of the previous scene means nothing here
    error_.clear();
    sceneCamera_ = options_.shot.cameraIndex;
    if (sceneCamera_ && *sceneCamera_ >= static_cast<int>(scene_->loaded.flat.cameras.size()))
        sceneCamera_.reset();
    rebuildEnvironment();
    resetCamera();
}

void Viewer::selectMaterialVariant(const std::string& nameOrIndex) {
    if (!scene_) return;
    scene::Scene& scene = scene_->loaded.scene;
    const std::optional<int> variant =
        nameOrIndex == "default" ? std::nullopt
                                 : std::optional<int>(scene::findMaterialVariant(scene, nameOrIndex));
    if (variant == scene_->variant) return;
    scene::selectMaterialVariant(scene, variant);
    scene_->variant = variant;
    scene_->gpu = std::make_unique<render::GpuScene>(scene, scene_->loaded.flat,
                                                     render::TextureSettings{options_.shot.anisotropy});
    if (scene_->animation.posed()) scene_->gpu->setPose(scene_->loaded.flat);
    scene_->picker.reset();
    std::cerr << "nacre-view: material variant "
              << (variant ? scene.materialVariants[static_cast<std::size_t>(*variant)]
                          : std::string("default"))
              << "\n";
    changed();
}

// ---- the camera -----------------------------------------------------------------------------------
// --camera as nacre-shot reads it: a camera the file lacks is bad input (std::out_of_range).
// A glTF camera is seen as posed (it may be animated); the framing camera frames the rest pose, as
// nacre-shot's chooseCamera does.
void Viewer::resetCamera() {
    if (!scene_) return;
    const float aspect = aspectRatio();
    const auto& loaded = scene_->loaded;
    const auto& rest = scene_->rest;
    render::CameraView chosen;
    if (!sceneCamera_) {
        chosen = loaded.flat.cameras.empty()
                     ? render::cameraFramingBounds(rest.boundsMin, rest.boundsMax, aspect)
                     : render::defaultCamera(loaded.scene, loaded.flat, aspect);
    } else {
        try {
            chosen = render::cameraFromScene(loaded.scene, loaded.flat, *sceneCamera_, aspect);
        } catch (const std::out_of_range& error) {
            throw std::out_of_range(scene_->file.string() + ": " + error.what());
        }
    }
    camera_.reset(chosen, 0.5 * (rest.boundsMin + rest.boundsMax));
    chosenView_ = camera_.view();
    changed();
}

// Exact comparison on purpose: any orbit, pan, zoom or fly changes one of them.
bool Viewer::cameraUnmoved() const {
    const render::CameraView& view = camera_.view();
    return view.eye == chosenView_.eye && view.worldFromCamera == chosenView_.worldFromCamera &&
           view.projection == chosenView_.projection && view.orthographic == chosenView_.orthographic;
}

void Viewer::useSceneCamera(std::optional<int> index) {
    sceneCamera_ = index;
    resetCamera();
}

void Viewer::nextSceneCamera() {
    if (!scene_) return;
    const int count = static_cast<int>(scene_->loaded.flat.cameras.size());
    if (count == 0) return;
    sceneCamera_ = sceneCamera_ ? (*sceneCamera_ + 1) % count : (count > 1 ? 1 : 0);
    resetCamera();
}

void Viewer::frameScene() {
    if (!scene_) return;
    const auto& rest = scene_->rest; // as the framing camera: the rest pose, which holds still
    camera_.frame(rest.boundsMin, rest.boundsMax, aspectRatio());
    changed();
}

// Freeze (or release) the culling camera where the view is now: moving away then shows what that
// frustum drops (the Renderer culls with it, the overlay colours the dropped).
void Viewer::toggleCullingLock() {
    if (state_.cullingLock)
        state_.cullingLock.reset();
    else
        state_.cullingLock = camera_.view();
    changed();
}

float Viewer::aspectRatio() const {
    const auto [width, height] = window_.framebufferSize();
    return width > 0 && height > 0
               ? static_cast<float>(width) / static_cast<float>(height)
               : static_cast<float>(options_.shot.width) / static_cast<float>(options_.shot.height);
}

void Viewer::changed() {
    dirty_ = true;
    pickStale_ = true;
    framesToDraw_ = FRAMES_AFTER_EVENT;
}

void Viewer::touched() {
    framesToDraw_ = FRAMES_AFTER_EVENT;
}

// ---- the animation --------------------------------------------------------------------------------
void Viewer::advanceAnimation() {
    if (!scene_ || !scene_->animation.playing()) {
        lastTick_.reset();
        return;
    }
    if (options_.frames > 0) {
        scene_->animation.step();
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (lastTick_) scene_->animation.advance(std::chrono::duration<double>(now - *lastTick_).count());
    lastTick_ = now;
}

void Viewer::applyPose() {
    if (!scene_ || !scene_->animation.update()) return;
    app::LoadedScene& loaded = scene_->loaded;
    flattenAgain(loaded);
    scene_->gpu->setPose(loaded.flat);
    followPose(scene_->lights, loaded.flat);
    scene_->picker.reset();
    if (sceneCamera_ || !loaded.flat.cameras.empty()) {
        // A glTF camera follows its node while the user leaves it alone.
        if (cameraUnmoved()) resetCamera();
    }
    changed();
}

void Viewer::setMorphWeight(const ScriptEvent& event) {
    const std::string where = "line " + std::to_string(event.line) + ": weight: ";
    const auto index = [&](std::size_t argument) {
        const double value = event.number(argument);
        if (value < 0 || value != std::floor(value) || value > 1e9)
            throw ScriptError(where + "expected an index, got '" + event.arguments[argument] + "'");
        return static_cast<std::size_t>(value);
    };
    const std::size_t node = index(0), target = index(1);
    const double weight = event.number(2);
    const scene::MeshInstance* found = nullptr;
    if (scene_)
        for (const auto& instance : scene_->loaded.flat.meshes)
            if (static_cast<std::size_t>(instance.node) == node && !instance.morphWeights.empty())
                found = &instance;
    if (!found)
        throw ScriptError(where + "node " + event.arguments[0] + " has no morph targets in the scene");
    std::vector<double> weights = found->morphWeights;
    if (target >= weights.size())
        throw ScriptError(where + "node " + event.arguments[0] + " has " + std::to_string(weights.size()) +
                          " morph target(s), no target " + event.arguments[1]);
    weights[target] = weight;
    scene_->animation.setWeights(found->node, std::move(weights));
    applyPose();
}

// ---- what is under the cursor -----------------------------------------------------------------------
void Viewer::setCursor(double x, double y) {
    cursor_ = {x, y};
    pickStale_ = true;
    touched();
}

const app::PickResult* Viewer::picked() {
    if (!scene_ || !cursor_) return nullptr;
    if (!scene_->picker) {
        scene_->picker = std::make_unique<app::ScenePicker>(scene_->loaded, *scene_->gpu);
        pickStale_ = true;
    }
    if (pickStale_) {
        const auto [width, height] = window_.framebufferSize();
        pick_ = scene_->picker->pick(camera_.view(), std::max(width, 1), std::max(height, 1), cursor_->x,
                                     cursor_->y);
        pickStale_ = false;
    }
    return &pick_;
}

void Viewer::printPick(std::ostream& out) {
    const app::PickResult* pick = picked();
    if (!pick) {
        out << "pick: no cursor (script event 'cursor X Y') or no scene\n";
        return;
    }
    out << "pick " << cursor_->x << " " << cursor_->y << ": " << (*pick ? "hit" : "nothing") << "\n";
    if (!*pick) return;
    out << "node " << pick->node << " " << pick->nodeName << "\n";
    out << "mesh " << pick->mesh << " " << pick->meshName << " primitive " << pick->primitive << "\n";
    out << "material " << pick->material << " " << pick->materialName << "\n";
    for (const auto& line : app::describeMaterial(*pick->materialData)) out << line << "\n";
    out << "position " << pick->position.x << " " << pick->position.y << " " << pick->position.z << "\n";
}

std::vector<std::string> Viewer::takeGlErrors() {
    std::vector<std::string> errors = std::move(glErrors_);
    glErrors_.clear();
    for (auto& error : debug_.takeErrors()) errors.push_back(std::move(error));
    return errors;
}

// ---- shaders and the environment --------------------------------------------------------------------
// A new render::Renderer (its programs compile on first use) and CullingOverlay render the current
// frame; when an environment shader (env_*, or an include) changed, the GpuEnvironment is rebuilt
// too, its programs compiled from the new files (and the preprocessing cache bypassed from then on,
// or it would hand back results of the old shaders). When a shader fails to compile or link, the
// previous objects stay and the message is shown.
void Viewer::reloadShaders(bool environmentTouched) {
    for (auto& error : debug_.takeErrors()) glErrors_.push_back(std::move(error));
    auto previous = std::move(renderer_);
    auto previousOverlay = std::move(overlay_);
    auto previousEnvironment = std::move(environment_);
    auto previousChannelPass = std::move(channelPass_);
    const bool previousEdited = environmentShadersEdited_;
    renderer_ = std::make_unique<render::Renderer>(shaderRoot_);
    auto previousAccumulation = std::move(accumulation_); // made again, from the new shaders
    try {
        overlay_ = std::make_unique<render::CullingOverlay>(shaderRoot_); // compiles its program now
        if (previousChannelPass) channelPass_ = std::make_unique<ChannelViewPass>(shaderRoot_); // and its own
        if (environmentTouched && environmentMap_) {
            environmentShadersEdited_ = true;
            rebuildEnvironment();
        } else {
            environment_ = std::move(previousEnvironment);
        }
        const auto [width, height] = window_.framebufferSize();
        if (width > 0 && height > 0) renderImage(width, height);
        shaderError_.clear();
        message_ = "shaders reloaded from " + shaderRoot_.string();
        std::cerr << "nacre-view: " << message_ << "\n";
    } catch (const std::exception& error) {
        renderer_ = std::move(previous);
        accumulation_ = std::move(previousAccumulation);
        overlay_ = std::move(previousOverlay);
        channelPass_ = std::move(previousChannelPass);
        if (previousEnvironment) environment_ = std::move(previousEnvironment);
        environmentShadersEdited_ = previousEdited;
        shaderError_ = std::string("shader reload failed, the previous shaders stay: ") + error.what();
        std::cerr << "nacre-view: " << shaderError_ << "\n";
        debug_.takeErrors(); // the compiler's message, said above: not an internal error
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glUseProgram(0);
    }
    changed();
}

void Viewer::rebuildEnvironment() {
    environment_.reset();
    if (!environmentMap_ || !state_.environmentOn || !scene_) return;
    render::EnvironmentSettings settings = state_.environmentSettings;
    settings.sceneMinimumRoughness = scene_->gpu->minimumRoughness();
    if (environmentShadersEdited_) settings.useCache = false;
    environment_ = std::make_unique<render::GpuEnvironment>(*environmentMap_, settings, shaderRoot_);
    app::warnIfCacheNotWritten(environment_->stats(), "nacre-view");
    changed();
}

// ---- one frame ------------------------------------------------------------------------------------
void Viewer::setFrameHooks(std::function<void()> beforeFrame, std::function<void()> drawPanel) {
    beforeFrame_ = std::move(beforeFrame);
    drawPanel_ = std::move(drawPanel);
}

void Viewer::drawFrame(const std::filesystem::path& screenshotFile) {
    if (beforeFrame_) beforeFrame_();
    advanceAnimation();
    applyPose();
    auto [width, height] = window_.framebufferSize();
    if (framesToDraw_ > 0) --framesToDraw_;
    if (width <= 0 || height <= 0) return; // minimized
    if (width != presenter_.width() || height != presenter_.height()) {
        const bool unmoved = cameraUnmoved();
        camera_.setAspect(static_cast<float>(width) / static_cast<float>(height));
        if (unmoved) chosenView_ = camera_.view(); // a resize is not a move: a glTF camera still follows
        dirty_ = true;
    }
    const bool screenshotDue = !screenshotFile.empty() || screenshotRequested_;
    // A screenshot of the final image writes its PNG and its EXR from one frame: the frame shown keeps
    // its radiance (FrameSettings::keepRadiance), rendered again only if the one on screen did not.
    // An accumulated image writes the samples it has (its EXR rendered at the screenshot).
    if (screenshotDue && state_.view == 0 && scene_ && !keptRadiance_ && stillSamples() == 1) dirty_ = true;
    if (dirty_)
        renderImage(width, height, screenshotDue);
    else if (accumulating())
        accumulateSample(width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    presenter_.blitToWindow();
    if (screenshotDue) {
        std::filesystem::path file = screenshotFile;
        if (file.empty()) file = "nacre-view-" + std::to_string(++screenshotCount_) + ".png";
        screenshotRequested_ = false;
        saveScreenshot(file);
    }
    if (options_.panel && state_.panelVisible && drawPanel_) drawPanel_();
    window_.swapBuffers();
    ++framesDrawn_;
}

// The scene's lights as nacre-shot makes them, with the edits; the default light follows the
// current camera.
render::LightSet Viewer::lights(const render::CameraView& view) const {
    render::LightSet set = render::lightsFromScene(scene_->loaded.scene, scene_->loaded.flat, view);
    applyLightEdits(set, scene_->lights, view);
    app::addDefaultLight(set, view, options_.shot.defaultLight, environment_ != nullptr);
    return set;
}

render::FrameSettings Viewer::frameSettings(int width, int height, render::Output output) const {
    render::FrameSettings settings = state_.settings;
    settings.width = width;
    settings.height = height;
    settings.output = output;
    settings.cullingView = state_.cullingLock;
    return settings;
}

// The frame never leaves the GPU: the final image is shown straight from the Renderer's display
// texture, a channel view remapped from its AOV texture into the presenter's image.
void Viewer::renderImage(int width, int height, bool keepRadiance) {
    dirty_ = false;
    keptRadiance_ = false;
    presenter_.resize(width, height);
    if (!scene_) { // no scene yet: the G-buffer views' dark grey, uncovered
        presenter_.showEmpty();
        return;
    }
    const render::CameraView& view = camera_.view();
    const bool final = state_.view == 0;
    render::FrameSettings settings =
        frameSettings(width, height, final ? render::Output::Display : render::Output::AovImage);
    if (!final) settings.aov = static_cast<render::Aov>(state_.view - 1);
    settings.keepRadiance = final && keepRadiance;
    if (final && stillSamples() > 1) {
        // The first of the still image's samples; each frame after adds one (accumulateSample).
        settings.keepRadiance = false;
        if (!accumulation_) accumulation_ = std::make_unique<render::Supersampler>(shaderRoot_);
        accumulation_->beginProgressive(stillSamples());
        stats_ = accumulation_->addSample(*renderer_, *scene_->gpu, view, lights(view), settings,
                                          environment_.get());
        keptRadiance_ = false;
        presenter_.showTexture(accumulation_->displayTexture());
        overlayDrawn_ = false;
        return;
    }
    if (accumulation_) accumulation_->endProgressive();
    stats_ = renderer_->render(*scene_->gpu, view, lights(view), settings, environment_.get());
    keptRadiance_ = settings.keepRadiance;
    if (final) {
        presenter_.showTexture(renderer_->outputTexture());
    } else {
        if (!channelPass_) channelPass_ = std::make_unique<ChannelViewPass>(shaderRoot_);
        channelRange_ = channelPass_->draw(settings.aov, renderer_->outputTexture(), presenter_.drawTarget(),
                                           width, height);
    }
    overlayDrawn_ = false;
    if (state_.overlayOn) {
        // Over a copy of the frame, seen through the current camera, visibility from the frozen
        // culling camera when there is one.
        const render::CameraView& culling = state_.cullingLock ? *state_.cullingLock : view;
        overlayStats_ = overlay_->draw(*scene_->gpu, view, culling, presenter_.drawTarget(true), width,
                                       height, state_.overlaySettings);
        overlayDrawn_ = true;
    }
}

int Viewer::stillSamples() const {
    if (state_.view != 0 || state_.overlayOn || state_.settings.postAa != render::PostAa::None) return 1;
    return options_.shot.samples.value_or(app::DEFAULT_SHOT_SAMPLES);
}

bool Viewer::accumulating() const {
    return scene_ && accumulation_ && state_.view == 0 && stillSamples() > 1 &&
           accumulation_->progressiveSamples() > 0 && !accumulation_->progressiveComplete();
}

// One more jittered sample of the still image, and the mean so far shown.
void Viewer::accumulateSample(int width, int height) {
    const render::CameraView& view = camera_.view();
    render::FrameSettings settings = frameSettings(width, height, render::Output::Display);
    stats_ =
        accumulation_->addSample(*renderer_, *scene_->gpu, view, lights(view), settings, environment_.get());
    presenter_.showTexture(accumulation_->displayTexture());
}

// The PNG is the window's back buffer as presented (the panel not yet drawn); where the window has
// no alpha channel, alpha is the presented image's: the frame's coverage, as nacre-shot writes it
// (and the overlay's opaque lines). The EXR beside it is the frame's linear radiance, rendered by the
// same Renderer, or the G-buffer channel's floats, which the channel view's frame holds already.
void Viewer::saveScreenshot(const std::filesystem::path& file) {
    const int width = presenter_.width(), height = presenter_.height();
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    std::vector<std::uint8_t> pixels(rows.size());
    const std::size_t stride = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride,
                    pixels.data() + static_cast<std::size_t>(y) * stride);
    if (window_.alphaBits() == 0 || state_.view != 0) {
        const std::vector<std::uint8_t> alpha = presenter_.presentedAlpha();
        for (std::size_t i = 0; i < alpha.size(); ++i) pixels[4 * i + 3] = alpha[i];
    }
    image::writePng8(file, width, height, 4, pixels.data());

    std::filesystem::path exr = file;
    exr.replace_extension(".exr");
    if (scene_ && state_.view == 0 && samplesShown() > 0) {
        // The accumulated image's radiance: its samples' offsets, rendered now (the renderer's sum is
        // then this image's, and the still image starts again).
        const render::CameraView& view = camera_.view();
        render::FrameSettings settings = frameSettings(width, height, render::Output::Radiance);
        accumulation_->renderOffsets(*renderer_, *scene_->gpu, view, lights(view), settings,
                                     environment_.get(), accumulation_->progressiveOffsets());
        image::writeExrFloat(exr, image::ImageF{width, height, 4, accumulation_->readLinear()});
        dirty_ = true;
    } else if (scene_) {
        // The frame shown: its AOV floats, or the radiance it kept (drawFrame).
        image::writeExrFloat(exr, image::ImageF{width, height, 4, renderer_->readLinear()});
    } else {
        image::writeExrFloat(exr, image::ImageF{width, height, 4, std::vector<float>(rows.size(), 0.0f)});
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::cerr << "nacre-view: wrote " << file.string() << " and " << exr.string() << "\n";
    message_ = "wrote " + file.string() + " and " + exr.string();
}

} // namespace nacre::view
