#include "render/Renderer.h"

#include "render/AovPass.h"
#include "render/BackgroundPass.h"
#include "render/DrawUploadPass.h"
#include "render/ForwardPass.h"
#include "render/GeometryPass.h"
#include "render/LightCullPass.h"
#include "render/LightUploadPass.h"
#include "render/LightVolumesPass.h"
#include "render/LightingPass.h"
#include "render/PostAaPass.h"
#include "render/ReadBack.h"
#include "render/ResolvePass.h"
#include "render/UnlitPass.h"
#include "render/VisibleSet.h"

#include <stdexcept>

namespace nacre::render {
namespace {

// One object per pass kind, made once: a pass keeps its GPU objects from frame to frame.
std::unique_ptr<FramePass> makePass(PassKind kind) {
    switch (kind) {
    case PassKind::Geometry:
        return std::make_unique<GeometryPass>();
    case PassKind::LightUpload:
        return std::make_unique<LightUploadPass>();
    case PassKind::LightCull:
        return std::make_unique<LightCullPass>();
    case PassKind::Lighting:
        return std::make_unique<LightingPass>();
    case PassKind::Aov:
        return std::make_unique<AovPass>();
    case PassKind::LightVolumes:
        return std::make_unique<LightVolumesPass>();
    case PassKind::Resolve:
        return std::make_unique<ResolvePass>();
    case PassKind::Forward:
        return std::make_unique<ForwardPass>();
    case PassKind::Background:
        return std::make_unique<BackgroundPass>();
    case PassKind::DrawUpload:
        return std::make_unique<DrawUploadPass>();
    case PassKind::Unlit:
        return std::make_unique<UnlitPass>();
    case PassKind::PostAa:
        return std::make_unique<PostAaPass>();
    }
    return nullptr;
}

std::optional<EnvironmentSummary> summarize(const GpuEnvironment* environment) {
    if (!environment) return std::nullopt;
    return EnvironmentSummary{environment->settings().background != EnvironmentBackground::None,
                              environment->stats().specularFromSh, environment->shOrder()};
}

} // namespace

Renderer::Renderer(std::filesystem::path shaderRoot) : resources_(std::move(shaderRoot)) {
    for (int kind = 0; kind < PASS_KIND_COUNT; ++kind)
        passes_[static_cast<std::size_t>(kind)] = makePass(static_cast<PassKind>(kind));
}

void Renderer::ensureTargets(const GpuScene& scene, const FrameSettings& settings) {
    const GBuffer* gbuffer = resources_.gbuffer.get();
    if (!gbuffer || gbuffer->width() != settings.width || gbuffer->height() != settings.height ||
        resources_.gbufferScene != &scene || gbuffer->layout() != GBuffer::layoutOf(plan_.targets)) {
        resources_.targets.reset();
        resources_.gbuffer = std::make_unique<GBuffer>(settings.width, settings.height, plan_.targets);
        resources_.targets = std::make_unique<FrameTargets>(*resources_.gbuffer);
        resources_.gbufferScene = &scene;
    }
    resources_.targets->ensure(plan_);
    resources_.timer.warmUp(plan_.path == RenderPath::Forward
                                ? (plan_.output == Output::Display
                                       ? resources_.targets->displayFramebuffer(plan_.keepRadiance)
                                       : resources_.targets->radianceFramebuffer())
                                : resources_.gbuffer->geometryPass.name());
}

FrameStats Renderer::render(const GpuScene& scene, const CameraView& view, const LightSet& lights,
                            const FrameSettings& settings, const GpuEnvironment* environment) {
    FrameStats stats;
    const double frameStart = nowMs();
    const FrameLights frameLights =
        prepareFrameLights(lights, settings, settings.lightCulling == LightCulling::Volumes);
    FramePlanInputs inputs{settings,
                           scene.features(),
                           summarizeLights(frameLights.all),
                           summarizeLights(frameLights.fullScreen),
                           summarizeLights(frameLights.volumes),
                           summarize(environment),
                           resources_.shFlatInputs};
    plan_ = planFrame(inputs);
    ensureTargets(scene, settings);

    // Reversed Z: clip depth in [0, 1] with near at 1 (docs/numerics.md); the depth test keeps the
    // greater value. GL state set outside the frame (an overlay, a GUI) is unknown to the cache.
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glViewport(0, 0, settings.width, settings.height);
    resources_.state.invalidate();

    const auto visible = visibleDrawables(scene, settings.cullingView ? *settings.cullingView : view, stats);
    const FrameContext frame{plan_,       settings, scene,      view, frameLights,
                             environment, visible,  resources_, stats};
    for (const PassKind kind : plan_.passes) pass(kind).run(frame);
    stats.lightCulling = plan_.lightCullingName();
    stats.path = plan_.path == RenderPath::Forward ? "forward" : "deferred";

    lastScene_ = &scene;
    lastView_ = view;
    lastSettings_ = settings;
    glFinish();
    LightCullPass::collect(resources_.tiles, stats);
    resources_.timer.collect(stats);
    stats.frameMs = nowMs() - frameStart;
    return stats;
}

std::vector<float> Renderer::renderKeptAov(Aov aov, int channels) {
    std::vector<float> values(static_cast<std::size_t>(lastSettings_.width) *
                              static_cast<std::size_t>(lastSettings_.height) *
                              static_cast<std::size_t>(channels));
    renderKeptAovInto(aov, channels, values.data());
    return values;
}

void Renderer::renderKeptAovInto(Aov aov, int channels, float* values) {
    if (!lastScene_ || (plan_.keptAovs & aovBit(aov)) == 0)
        throw std::logic_error("Renderer::renderKeptAov: the last frame did not keep this AOV "
                               "(FrameSettings::keptAovs, on the deferred path)");
    FrameStats stats;
    FrameSettings settings = lastSettings_;
    settings.aov = aov;
    const FrameLights noLights;
    const std::vector<const Drawable*> noDrawables;
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glViewport(0, 0, settings.width, settings.height);
    resources_.state.invalidate();
    const FrameContext frame{plan_,   settings,    *lastScene_, lastView_, noLights,
                             nullptr, noDrawables, resources_,  stats};
    pass(PassKind::Aov).run(frame);
    resources_.timer.collect(stats); // its queries answered, so that the next frame's are its own
    readFloatChannelsInto(resources_.targets->aov, settings.width, settings.height, channels, values);
}

const gl::Texture& Renderer::linearOutput() const {
    return plan_.output == Output::AovImage ? resources_.targets->aov : resources_.targets->radiance;
}

const gl::Texture& Renderer::displayOutput() const {
    return plan_.has(PassKind::PostAa) ? resources_.targets->postDisplay : resources_.targets->display;
}

std::vector<std::uint8_t> Renderer::readDisplay() const {
    return readRgba8(displayOutput(), resources_.gbuffer->width(), resources_.gbuffer->height());
}

void Renderer::readDisplayInto(std::uint8_t* pixels) const {
    readRgba8Into(displayOutput(), resources_.gbuffer->width(), resources_.gbuffer->height(), pixels);
}

void Renderer::readLinearInto(float* values) const {
    readFloatChannelsInto(linearOutput(), resources_.gbuffer->width(), resources_.gbuffer->height(), 4,
                          values);
}

std::vector<float> Renderer::readLinear() const {
    return readRgba32f(linearOutput(), resources_.gbuffer->width(), resources_.gbuffer->height());
}

const gl::Texture& Renderer::sampleSum() const {
    if (!resources_.targets || !plan_.sumsSamples)
        throw std::logic_error("Renderer::sampleSum: the last frame added nothing to a sample sum");
    return resources_.targets->sampleSum;
}

GLuint Renderer::outputTexture() const {
    if (!resources_.targets) return 0;
    if (plan_.sumsSamples) return resources_.targets->sampleSum.name();
    return plan_.output == Output::Display ? displayOutput().name() : linearOutput().name();
}

std::size_t Renderer::gbufferBytes() const {
    return resources_.gbuffer ? resources_.gbuffer->bytes() + resources_.targets->bytes() : 0;
}

} // namespace nacre::render
