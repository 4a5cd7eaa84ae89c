// The forward path (FrameSettings::path = RenderPath::Forward): one pass over the visible geometry in
// the G-buffer pass's draw order and depth test, each fragment shaded at once by gbuffer.frag with
// FORWARD (forward_shading.glsl: the same material code, light loop, environment term and display
// transform as the deferred path). Every light is evaluated at every shaded fragment, overdraw
// included: this is the baseline the deferred path's cost is measured against (nacre-bench,
// docs/lights.md). With an environment background, a full-screen pass then draws it where the depth
// buffer still holds its clear value (env_background.frag).
#include "render/Renderer.h"

#include <stdexcept>

namespace nacre::render {

void Renderer::forwardPass(const GpuScene& scene, const CameraView& view,
                           const std::vector<const Drawable*>& visible, const LightSet& lights,
                           const FrameSettings& settings, const GpuEnvironment* environment,
                           FrameStats& stats) {
    ForwardInputs forward;
    forward.toDisplay = settings.output == Output::Display;
    forward.defines.push_back({"FORWARD"});
    if (forward.toDisplay) {
        const auto displayDefines = displayVariant(settings.tonemap);
        forward.defines.insert(forward.defines.end(), displayDefines.begin(), displayDefines.end());
    }
    const std::vector<gl::ShaderDefine> lightDefines = uploadLights(lights, settings, stats);
    forward.defines.insert(forward.defines.end(), lightDefines.begin(), lightDefines.end());
    addFixedLightCount(forward.defines, false, lights.lights.size());
    forward.lightCount = static_cast<int>(lights.lights.size());
    if (environment) {
        forward.environment = environment;
        bindEnvironmentResources(*environment); // once: the draws set only their programs' uniforms
        const auto environmentDefines = environmentVariant(*environment, false); // the pass below draws it
        forward.defines.insert(forward.defines.end(), environmentDefines.begin(), environmentDefines.end());
    }
    forward.framebuffer = gbuffer_->ensureForwardTarget(forward.toDisplay);
    // Every light at every shaded fragment (per covered pixel, ignoring overdraw).
    stats.lightsPerPixelMean = static_cast<double>(lights.lights.size());
    stats.lightsPerPixelMax = lights.lights.size();
    stats.lightCulling = "none";
    stats.path = "forward";
    geometryPass(scene, view, visible, stats, &forward, &settings);
    if (!environment || environment->settings().background == EnvironmentBackground::None) return;

    // The background: fullscreen.vert's triangle lies at depth 0, the reversed-Z clear value, so with
    // GL_EQUAL it covers exactly the pixels no surface was drawn on.
    beginPass("background");
    std::vector<gl::ShaderDefine> defines = environmentVariant(*environment);
    if (forward.toDisplay) {
        const auto displayDefines = displayVariant(settings.tonemap);
        defines.insert(defines.end(), displayDefines.begin(), displayDefines.end());
    }
    const gl::Program& background = program(
        "env_background",
        {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "env_background.frag"}}, defines, stats);
    setEnvironmentUniforms(background, *environment, view);
    background.set("uOrthographic", view.orthographic ? 1 : 0);
    background.set("uViewForward", view.forward());
    background.set("uImageSize", glm::vec2(settings.width, settings.height));
    if (forward.toDisplay) background.set("uExposureEv", settings.exposureEv);
    glUseProgram(background.name());
    glBindVertexArray(emptyVertexArray_.name());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_EQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_GREATER);
    glDisable(GL_DEPTH_TEST);
    ++stats.drawCalls;
    endPass(stats);
}

} // namespace nacre::render
