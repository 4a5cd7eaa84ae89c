#include "render/LightingPass.h"

#include "render/Bindings.h"

#include <cstdlib>

namespace nacre::render {

void LightingPass::run(const FrameContext& frame) {
    const FramePlan& plan = frame.plan;
    const CameraView& view = frame.view;
    const bool volumes = plan.lighting == LightingMode::Volumes;
    const bool lightCount = plan.lighting == LightingMode::LightCount;
    const bool toDisplay = plan.output == Output::Display && !volumes;
    // Volumes: the full-screen lights into the radiance, which the volumes then add to.
    const GLuint framebuffer = lightCount         ? frame.targets().aovFramebuffer()
                               : plan.sumsSamples ? frame.targets().sampleSumFramebuffer()
                               : toDisplay        ? frame.targets().displayFramebuffer(plan.keepRadiance)
                                                  : frame.targets().radianceFramebuffer();
    frame.beginPass("lighting", framebuffer);
    static const bool earlyZ = std::getenv("NACRE_EXP_EARLYZ") != nullptr;
    if (earlyZ) {
        const float black[4] = {0, 0, 0, 1};
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, black);
    }
    const bool tiled = plan.has(PassKind::LightCull);
    const GpuEnvironment* environment = lightCount ? nullptr : frame.environment;
    const gl::Program& lighting = frame.program(
        "lighting", {{GL_VERTEX_SHADER, "screen_pass.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}},
        plan.lightingDefines);
    lighting.set("uLightCount", static_cast<int>(frame.uploadedLights().size()));
    if (tiled) {
        const TileLists& tiles = frame.resources.tiles;
        lighting.set("uTileCountX", tiles.countX);
        lighting.set("uTileStride", tiles.stride);
        glBindTextureUnit(unit(shading::TILE_LISTS_UNIT), tiles.listTexels.name());
    }
    lighting.set("uOrthographic", view.orthographic ? 1 : 0);
    lighting.set("uViewForward", view.forward());
    if (toDisplay) lighting.set("uExposureEv", frame.settings.exposureEv);
    // Only covered pixels are shaded (coveredPixelsOnly): the background is cleared here, or drawn by
    // the background pass that follows.
    // A sample added to a sum: only the first sample clears it, and the background adds nothing (0).
    if (plan.sumsSamples) {
        constexpr float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        if (plan.clearsSampleSum) glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, zero);
    } else if (!plan.has(PassKind::Background)) {
        clearBackground(framebuffer, toDisplay, toDisplay && plan.keepRadiance);
    }
    setPositionReconstruction(lighting, view, frame.settings.width, frame.settings.height);
    bindGBufferInputs(frame.gbuffer(), true, true);
    bindLayerResources(frame.scene);
    if (environment) {
        bindEnvironmentResources(*environment);
        setEnvironmentUniforms(lighting, *environment, view);
    }
    glUseProgram(lighting.name());
    PipelineState state = coveredPixelsOnly();
    state.framebufferSrgb = true; // the display target's store applies the sRGB curve (GBuffer.h)
    if (plan.sumsSamples) addToSampleSum(state); // display-linear values: the sum is not sRGB
    if (earlyZ) {
        state.depthTest = true;
        state.depthFunc = GL_LESS;
        state.depthWrite = false;
    }
    frame.resources.state.apply(state);
    frame.drawFullScreen();
    frame.resources.state.apply(PipelineState{});
    frame.endPass();
}

} // namespace nacre::render
