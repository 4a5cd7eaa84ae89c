// The forward path (FrameSettings::path = RenderPath::Forward): one pass over the visible geometry in
// the G-buffer pass's draw order and depth test, each fragment shaded at once by gbuffer.frag with
// FORWARD (forward_shading.glsl: the same material code, light loop and display transform as the
// deferred path). Every light is evaluated at every shaded fragment, overdraw included: this is the
// baseline the deferred path's cost is measured against (nacre-bench, docs/lights.md).
#include "render/Renderer.h"

#include <stdexcept>

namespace nacre::render {

void Renderer::forwardPass(const GpuScene& scene, const CameraView& view,
                           const std::vector<const Drawable*>& visible, const LightSet& lights,
                           const FrameSettings& settings, const GpuEnvironment* environment,
                           FrameStats& stats) {
    if (environment)
        throw std::invalid_argument("the forward path has no environment term: render it deferred");
    ForwardInputs forward;
    forward.toDisplay = settings.output == Output::Display;
    forward.defines.push_back({"FORWARD"});
    if (forward.toDisplay) forward.defines.push_back({"OUTPUT_DISPLAY"});
    const std::vector<gl::ShaderDefine> lightDefines = uploadLights(lights, settings, stats);
    forward.defines.insert(forward.defines.end(), lightDefines.begin(), lightDefines.end());
    addFixedLightCount(forward.defines, false, lights.lights.size());
    forward.lightCount = static_cast<int>(lights.lights.size());
    forward.framebuffer = gbuffer_->ensureForwardTarget(forward.toDisplay);
    // Every light at every shaded fragment (per covered pixel, ignoring overdraw).
    stats.lightsPerPixelMean = static_cast<double>(lights.lights.size());
    stats.lightsPerPixelMax = lights.lights.size();
    stats.lightCulling = "none";
    stats.path = "forward";
    geometryPass(scene, view, visible, stats, &forward, &settings);
}

} // namespace nacre::render
