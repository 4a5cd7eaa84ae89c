#include "render/FramePass.h"

#include "render/Bindings.h"

namespace nacre::render {

// screen_pass.vert's outputs with the SH coefficients (SH_FLAT_INPUTS): gl_Position 4, the clip-to-world
// matrix 16, pixel scale 2, view direction 3, orthographic flag 1, exposure 1, tile grid 2, environment
// rotation 9 and levels 3, nine coefficients 27. GL 4.5 guarantees 64 vertex output components
// (desktop drivers and llvmpipe give 128); without room for them the coefficients stay uniforms.
constexpr GLint SCREEN_PASS_COMPONENTS_WITH_SH = 68;

FrameResources::FrameResources(std::filesystem::path shaderRoot)
    : programs(std::move(shaderRoot)), emptyVertexArray(gl::VertexArray::create()) {
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxLightTexels);
    glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &uniformOffsetAlignment);
    GLint vertexOutputs = 0, fragmentInputs = 0;
    glGetIntegerv(GL_MAX_VERTEX_OUTPUT_COMPONENTS, &vertexOutputs);
    glGetIntegerv(GL_MAX_FRAGMENT_INPUT_COMPONENTS, &fragmentInputs);
    shFlatInputs = std::min(vertexOutputs, fragmentInputs) >= SCREEN_PASS_COMPONENTS_WITH_SH;
}

void FrameContext::beginPass(const char* name, GLuint framebuffer) const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    resources.timer.begin(name);
}

void FrameContext::drawFullScreen() const {
    glBindVertexArray(resources.emptyVertexArray.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++stats.drawCalls;
}

glm::mat4 clipToWorld(const CameraView& view) {
    return glm::mat4(glm::inverse(glm::dmat4(view.viewProjection())));
}

void setPositionReconstruction(const gl::Program& program, const CameraView& view, int width, int height) {
    program.set("uClipToWorld", clipToWorld(view));
    program.set("uPixelToNdc",
                glm::vec2(2.0f / static_cast<float>(width), 2.0f / static_cast<float>(height)));
}

void bindEnvironmentResources(const GpuEnvironment& environment) {
    if (environment.stats().specularFromSh)
        glBindBufferBase(GL_UNIFORM_BUFFER, unit(shading::ENV_SH_RADIANCE_BLOCK),
                         environment.shRadianceBlock());
    else
        glBindTextureUnit(unit(shading::ENV_SPECULAR_UNIT), environment.specularCube());
    glBindTextureUnit(unit(shading::ENV_DFG_UNIT), environment.dfgTable());
    glBindBufferBase(GL_UNIFORM_BUFFER, unit(shading::ENV_SH_BLOCK), environment.shBlock());
}

void setEnvironmentUniforms(const gl::Program& program, const GpuEnvironment& environment,
                            const CameraView& view) {
    const bool specularFromSh = environment.stats().specularFromSh;
    program.set("uEnvFromWorld", environment.environmentFromWorld());
    program.set("uEnvIntensity", environment.settings().intensity);
    program.set("uEnvMaxLevel", environment.maxLevel());
    if (environment.settings().background == EnvironmentBackground::None) return;
    program.set("uClipToWorld", clipToWorld(view));
    // "blur" shows the level of perceptual roughness 0.3: the map's structure stays readable
    // while its texels (and a cube face's resolution) no longer show.
    constexpr float BLURRED_BACKGROUND_ROUGHNESS = 0.3f;
    const bool sharp = environment.settings().background == EnvironmentBackground::Sharp;
    // Without the cube, the blurred background is the SH radiance seen through a rough lobe.
    constexpr float SH_BACKGROUND_ROUGHNESS = 0.5f;
    program.set("uBackgroundLevel", specularFromSh ? SH_BACKGROUND_ROUGHNESS
                                    : sharp        ? 0.0f
                                                   : BLURRED_BACKGROUND_ROUGHNESS * environment.maxLevel());
}

PipelineState coveredPixelsOnly() {
    PipelineState state;
    state.depthTest = true;
    state.depthFunc = GL_LESS;
    state.depthWrite = false;
    return state;
}

void clearBackground(GLuint framebuffer, bool toDisplay, bool keepRadiance) {
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const float opaqueBlack[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, toDisplay ? opaqueBlack : zero);
    if (keepRadiance) glClearNamedFramebufferfv(framebuffer, GL_COLOR, 1, zero);
}

void addToSampleSum(PipelineState& state) {
    state.blend = true;
    state.blendSource = GL_ONE;
    state.blendDestination = GL_ONE;
}

void bindGBufferInputs(const GBuffer& gbuffer, bool specular, bool emission) {
    glBindTextureUnit(GBUFFER_SURFACE, gbuffer.surface.name());
    if (specular && gbuffer.hasSpecular()) glBindTextureUnit(GBUFFER_SPECULAR, gbuffer.specular.name());
    if (emission && gbuffer.hasEmission()) glBindTextureUnit(GBUFFER_EMISSION, gbuffer.emission.name());
    // The coat changes every light's and the emission's contribution: every reader has it.
    if (gbuffer.hasCoat()) glBindTextureUnit(GBUFFER_COAT, gbuffer.coat.name());
    if (gbuffer.hasSheen()) glBindTextureUnit(GBUFFER_SHEEN, gbuffer.sheen.name());
    if (gbuffer.hasAnisotropy()) glBindTextureUnit(GBUFFER_ANISOTROPY, gbuffer.anisotropy.name());
    if (gbuffer.hasIridescence()) glBindTextureUnit(GBUFFER_IRIDESCENCE_UNIT, gbuffer.iridescence.name());
    if (gbuffer.hasIds()) glBindTextureUnit(GBUFFER_IDS, gbuffer.ids.name());
}

void bindLayerResources(const GpuScene& scene) {
    if (scene.features().sheenTarget)
        glBindTextureUnit(unit(shading::SHEEN_ALBEDO_UNIT), scene.sheenAlbedoTable());
}

} // namespace nacre::render
