#include "render/Renderer.h"

#include "math/Frustum.h"
#include "shading/Lights.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace nacre::render {
namespace {

double nowMs() {
    using clock = std::chrono::steady_clock;
    return std::chrono::duration<double, std::milli>(clock::now().time_since_epoch()).count();
}

std::string variantName(const std::string& kind, const std::vector<gl::ShaderDefine>& defines) {
    std::string name = kind;
    for (const auto& define : defines)
        name += "+" + define.name + (define.value == "1" ? "" : "=" + define.value);
    return name;
}

void addIf(std::vector<gl::ShaderDefine>& defines, bool condition, const char* name) {
    if (condition) defines.push_back({name});
}

glm::mat3 uvMatrix(const scene::TextureRef& ref) {
    return ref.transform ? ref.transform->matrix() : glm::mat3(1.0f);
}

// Texture units of gbuffer.frag's samplers, in the order of its uTexCoord[] / uUvTransform[] slots.
enum TextureSlot {
    SLOT_BASE_COLOR,
    SLOT_METAL_ROUGH,
    SLOT_NORMAL,
    SLOT_OCCLUSION,
    SLOT_EMISSIVE,
    SLOT_SPECULAR,
    SLOT_SPECULAR_COLOR,
    SLOT_COUNT
};

} // namespace

// screen_pass.vert's outputs with the SH coefficients (SH_FLAT_INPUTS): gl_Position 4, the clip-to-world
// matrix 16, pixel scale 2, view direction 3, orthographic flag 1, exposure 1, tile grid 2, environment
// rotation 9 and levels 3, nine coefficients 27. GL 4.5 guarantees 64 vertex output components
// (desktop drivers and llvmpipe give 128); without room for them the coefficients stay uniforms.
constexpr GLint SCREEN_PASS_COMPONENTS_WITH_SH = 68;

Renderer::Renderer(std::filesystem::path shaderRoot)
    : shaderRoot_(std::move(shaderRoot)), emptyVertexArray_(gl::VertexArray::create()) {
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxLightTexels_);
    GLint vertexOutputs = 0, fragmentInputs = 0;
    glGetIntegerv(GL_MAX_VERTEX_OUTPUT_COMPONENTS, &vertexOutputs);
    glGetIntegerv(GL_MAX_FRAGMENT_INPUT_COMPONENTS, &fragmentInputs);
    shFlatInputs_ = std::min(vertexOutputs, fragmentInputs) >= SCREEN_PASS_COMPONENTS_WITH_SH;
}

void Renderer::beginPass(const std::string& name) {
    currentPass_ = name;
    passStartMs_ = nowMs();
    timer_.begin(name);
}

void Renderer::endPass(FrameStats& stats) {
    timer_.end();
    stats.passes.push_back({currentPass_, 0.0, nowMs() - passStartMs_});
}

const gl::Program& Renderer::program(const std::string& kind, const std::vector<gl::ShaderStage>& stages,
                                     const std::vector<gl::ShaderDefine>& defines, FrameStats& stats) {
    const std::string name = variantName(kind, defines);
    if (std::find(stats.variants.begin(), stats.variants.end(), name) == stats.variants.end())
        stats.variants.push_back(name);
    auto found = programs_.find(name);
    if (found == programs_.end())
        found = programs_.emplace(name, gl::Program::build(shaderRoot_, stages, defines)).first;
    return found->second;
}

FrameStats Renderer::render(const GpuScene& scene, const CameraView& view, const LightSet& lights,
                            const FrameSettings& settings, const GpuEnvironment* environment) {
    FrameStats stats;
    const double frameStart = nowMs();
    const bool volumes = settings.lightCulling == LightCulling::Volumes &&
                         settings.path == RenderPath::Deferred && settings.output != Output::AovImage;
    // The forward path writes no G-buffer target: depth and its output only.
    const bool forward = settings.path == RenderPath::Forward && settings.output != Output::AovImage;
    if (!gbuffer_ || gbuffer_->width() != settings.width || gbuffer_->height() != settings.height ||
        gbufferScene_ != &scene || gbuffer_->hasStencil() != volumes || gbuffer_->depthOnly() != forward) {
        gbuffer_ =
            std::make_unique<GBuffer>(settings.width, settings.height, scene.features(), volumes, forward);
        gbufferScene_ = &scene;
        if (!timerWarmedUp_) {
            // llvmpipe reports a meaningless duration (about the time since the context was made) for
            // the first GL_TIME_ELAPSED query around the first rendering of a context: spend it on a
            // clear, and drop its result.
            const GLuint target = forward ? gbuffer_->ensureForwardTarget(settings.output == Output::Display)
                                          : gbuffer_->geometryPass.name();
            glBindFramebuffer(GL_FRAMEBUFFER, target);
            timer_.begin("warm-up");
            const float farDepth = 0.0f;
            glClearNamedFramebufferfv(target, GL_DEPTH, 0, &farDepth);
            timer_.collect();
            timerWarmedUp_ = true;
        }
    }
    // Reversed Z: clip depth in [0, 1] with near at 1 (docs/numerics.md); the depth test keeps the
    // greater value.
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glViewport(0, 0, settings.width, settings.height);

    const auto visible = cull(scene, settings.cullingView ? *settings.cullingView : view, stats);
    if (forward) {
        forwardPass(scene, view, visible, lights, settings, environment, stats);
    } else {
        geometryPass(scene, view, visible, stats);
        if (settings.output == Output::AovImage && settings.aov == Aov::LightCount) {
            lightingPass(view, lights, settings, nullptr, stats); // LIGHT_COUNT, into the AOV target
        } else if (settings.output == Output::AovImage) {
            aovPass(view, settings.aov, stats);
        } else if (volumes) {
            lightVolumesPass(view, lights, settings, environment, stats);
        } else {
            lightingPass(view, lights, settings, environment, stats);
        }
    }
    lastOutput_ = settings.output;

    glFinish();
    collectTileStats(stats);
    const auto gpuTimes = timer_.collect();
    for (std::size_t i = 0; i < gpuTimes.size() && i < stats.passes.size(); ++i)
        stats.passes[i].gpuMs = gpuTimes[i].second;
    stats.frameMs = nowMs() - frameStart;
    return stats;
}

std::vector<const Drawable*> Renderer::cull(const GpuScene& scene, const CameraView& view,
                                            FrameStats& stats) const {
    const double start = nowMs();
    // Frustum planes in camera-relative space; the object BVH drops subtrees outside a plane, accepts
    // subtrees inside all of them, and tests the objects of the others as brute force would (boxes
    // shifted by the eye in double first): the same set (docs/spatial.md). Drawn in the scene's order.
    const math::Frustum frustum = math::frustumFromViewProjection(view.viewProjection());
    std::vector<std::uint32_t> indices;
    scene.objectBvh().cull(frustum, view.eye, indices);
    spatial::sortObjectIndices(indices, scene.drawables().size());
    std::vector<const Drawable*> visible;
    visible.reserve(indices.size());
    for (const std::uint32_t index : indices) visible.push_back(&scene.drawables()[index]);
    stats.objectsTotal = scene.drawables().size();
    stats.objectsVisible = visible.size();
    stats.cullMs = nowMs() - start;
    return visible;
}

void Renderer::geometryPass(const GpuScene& scene, const CameraView& view,
                            const std::vector<const Drawable*>& visible, FrameStats& stats,
                            const ForwardInputs* forward, const FrameSettings* settings) {
    // The framebuffer is bound before the pass's timer query begins: llvmpipe loses the start time of
    // a query begun before a framebuffer change (it then reports the time since context creation).
    const GLuint framebuffer = forward ? forward->framebuffer : gbuffer_->geometryPass.name();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    beginPass(forward ? "forward" : "gbuffer");
    // Writes to the SRGB8_ALPHA8 targets (albedo; the forward path's display) are sRGB-encoded by the
    // store; the other targets are not sRGB formats, which GL_FRAMEBUFFER_SRGB leaves alone.
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    // Only the depth is cleared: its clear value 0 marks the background, and every later pass reads the
    // color targets only where a surface was drawn, so clearing them would be bandwidth for nothing.
    // The forward path's background is what the lighting pass writes there: opaque black for display,
    // zero radiance and coverage for EXR.
    if (forward) {
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        const float opaqueBlack[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, forward->toDisplay ? opaqueBlack : zero);
    }
    const float farDepth = 0.0f;
    glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &farDepth);

    const glm::mat4 viewProjection = view.viewProjection();
    const gl::ShaderStage stages[] = {{GL_VERTEX_SHADER, "gbuffer.vert"},
                                      {GL_FRAGMENT_SHADER, "gbuffer.frag"}};
    for (const Drawable* drawable : visible) {
        const GpuPrimitive& primitive = scene.primitive(drawable->mesh, drawable->primitive);
        const scene::Material& material = scene.material(primitive.material);
        const MaterialTextures& textures = scene.textures(primitive.material);
        const std::uint32_t vertex = primitive.vertexFeatures;
        const bool hasUv = (vertex & VERTEX_UV0) || (vertex & VERTEX_UV1);

        // The maps the draw samples; texture coordinates and tangents are interpolated only when one
        // needs them (a varying costs its interpolation at every fragment).
        const bool baseColorMap = hasUv && textures.baseColor;
        const bool metalRoughMap = hasUv && textures.metallicRoughness;
        const bool normalMap = hasUv && textures.normal && (vertex & VERTEX_TANGENTS);
        const bool occlusionMap = hasUv && textures.occlusion;
        const bool emissiveMap = scene.features().emission && hasUv && textures.emissive;
        const bool specularMap = scene.features().specularTarget && hasUv && textures.specular;
        const bool specularColorMap = scene.features().specularTarget && hasUv && textures.specularColor;
        const std::pair<bool, const scene::TextureRef*> maps[] = {
            {baseColorMap, &material.baseColorTexture},
            {metalRoughMap, &material.metallicRoughnessTexture},
            {normalMap, &material.normalTexture},
            {occlusionMap, &material.occlusionTexture},
            {emissiveMap, &material.emissiveTexture},
            {specularMap, &material.specularTexture},
            {specularColorMap, &material.specularColorTexture}};
        bool anyMap = false, anyMapOnUv1 = false, anyTransform = false;
        for (const auto& [used, ref] : maps) {
            anyMap |= used;
            anyMapOnUv1 |= used && ref->effectiveTexCoord() == 1;
            anyTransform |= used && ref->transform.has_value();
        }

        std::vector<gl::ShaderDefine> defines;
        addIf(defines, normalMap, "HAS_TANGENTS");
        addIf(defines, anyMap && (vertex & VERTEX_UV0), "HAS_UV0");
        addIf(defines, anyMapOnUv1 && (vertex & VERTEX_UV1), "HAS_UV1");
        // KHR_texture_transform only where a sampled map has one: the identity's matrix product per map
        // and fragment cost DamagedHelmet's G-buffer pass 4.5 ms (its uniforms load lane by lane).
        addIf(defines, anyTransform && anyMap, "HAS_UV_TRANSFORM");
        addIf(defines, vertex & VERTEX_COLOR0, "HAS_COLOR0");
        addIf(defines, baseColorMap, "BASECOLOR_MAP");
        addIf(defines, metalRoughMap, "METALROUGH_MAP");
        addIf(defines, normalMap, "NORMAL_MAP");
        addIf(defines, occlusionMap, "OCCLUSION_MAP");
        addIf(defines, emissiveMap, "EMISSIVE_MAP");
        addIf(defines, material.alphaMode == scene::AlphaMode::Mask, "ALPHA_MASK");
        addIf(defines, material.doubleSided, "DOUBLE_SIDED");
        addIf(defines, scene.features().specularTarget, "WRITE_SPECULAR");
        addIf(defines, specularMap, "SPECULAR_MAP");
        addIf(defines, specularColorMap, "SPECULAR_COLOR_MAP");
        addIf(defines, scene.features().emission, "WRITE_EMISSION");
        if (forward) defines.insert(defines.end(), forward->defines.begin(), forward->defines.end());
        const gl::Program& gbuffer =
            program(forward ? "forward" : "gbuffer", {stages[0], stages[1]}, defines, stats);

        // Model matrix relative to the eye, composed in double before the cast to float.
        glm::dmat4 relative = drawable->world;
        relative[3] = glm::dvec4(glm::dvec3(drawable->world[3]) - view.eye, 1.0);
        const glm::mat4 modelRelative = glm::mat4(relative);
        const glm::mat3 normalMatrix = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(drawable->world))));
        gbuffer.set("uModelRelative", modelRelative);
        gbuffer.set("uNormalMatrix", normalMatrix);
        gbuffer.set("uViewProjection", viewProjection);
        gbuffer.set("uBaseColorFactor", material.baseColorFactor);
        gbuffer.set("uMetallicFactor", material.metallicFactor);
        gbuffer.set("uRoughnessFactor", material.roughnessFactor);
        gbuffer.set("uNormalScale", material.normalScale);
        gbuffer.set("uOcclusionStrength", material.occlusionStrength);
        gbuffer.set("uEmission", material.emission());
        gbuffer.set("uAlphaCutoff", material.alphaCutoff);
        const float iorRatio = (material.ior - 1.0f) / (material.ior + 1.0f);
        gbuffer.set("uIorF0", iorRatio * iorRatio);
        gbuffer.set("uSpecularColorFactor", material.specularColorFactor);
        gbuffer.set("uSpecularWeight", material.specularFactor);
        if (forward) {
            gbuffer.set("uLightCount", forward->lightCount);
            gbuffer.set("uOrthographic", view.orthographic ? 1 : 0);
            gbuffer.set("uViewForward", view.forward());
            if (forward->toDisplay && settings) gbuffer.set("uExposureEv", settings->exposureEv);
            if (forward->environment) setEnvironmentUniforms(gbuffer, *forward->environment, view);
        }

        const scene::TextureRef* refs[SLOT_COUNT] = {
            &material.baseColorTexture,    &material.metallicRoughnessTexture, &material.normalTexture,
            &material.occlusionTexture,    &material.emissiveTexture,          &material.specularTexture,
            &material.specularColorTexture};
        const GLuint names[SLOT_COUNT] = {
            textures.baseColor, textures.metallicRoughness, textures.normal,       textures.occlusion,
            textures.emissive,  textures.specular,          textures.specularColor};
        GLint texCoords[SLOT_COUNT];
        glm::mat3 transforms[SLOT_COUNT];
        for (int slot = 0; slot < SLOT_COUNT; ++slot) {
            texCoords[slot] = refs[slot]->effectiveTexCoord();
            transforms[slot] = uvMatrix(*refs[slot]);
            if (names[slot] != 0) {
                glBindTextureUnit(static_cast<GLuint>(slot), names[slot]);
                glBindSampler(static_cast<GLuint>(slot), scene.sampler(refs[slot]->texture));
            }
        }
        glProgramUniform1iv(gbuffer.name(), gbuffer.uniform("uTexCoord[0]"), SLOT_COUNT, texCoords);
        glProgramUniformMatrix3fv(gbuffer.name(), gbuffer.uniform("uUvTransform[0]"), SLOT_COUNT, GL_FALSE,
                                  &transforms[0][0][0]);

        // glTF 2.0 §3.9.6: single-sided materials cull back faces; a mirroring transform flips the
        // winding of front faces (§3.7.4).
        if (material.doubleSided)
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(drawable->mirrored ? GL_CW : GL_CCW);

        glUseProgram(gbuffer.name());
        glBindVertexArray(primitive.vertexArray.name());
        if (primitive.indexed)
            glDrawElements(GL_TRIANGLES, primitive.elementCount, GL_UNSIGNED_INT, nullptr);
        else
            glDrawArrays(GL_TRIANGLES, 0, primitive.elementCount);
        ++stats.drawCalls;
        stats.triangles += static_cast<std::size_t>(primitive.elementCount) / 3;
    }
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    for (GLuint unit = 0; unit < SLOT_COUNT; ++unit) glBindSampler(unit, 0);
    endPass(stats);
}

void Renderer::addFixedLightCount(std::vector<gl::ShaderDefine>& defines, bool tiled,
                                  std::size_t lightCount) {
    if (!tiled && lightCount <= static_cast<std::size_t>(shading::MAX_FIXED_LIGHT_COUNT))
        defines.push_back({"FIXED_LIGHT_COUNT", std::to_string(lightCount)});
}

std::vector<GpuLight> Renderer::withRadii(const LightSet& lights, const FrameSettings& settings) {
    // Each light's radius of influence (classic.w) for this frame's exposure and cut-off.
    std::vector<GpuLight> result = lights.lights;
    const float cutoff = settings.lightCutoff > 0.0f
                             ? shading::lightCutoffIlluminance(settings.lightCutoff, settings.exposureEv)
                             : 0.0f;
    for (GpuLight& light : result) {
        const bool directional =
            static_cast<int>(light.directionType.w) == static_cast<int>(LightType::Directional);
        const float intensity =
            std::max({light.intensityModel.x, light.intensityModel.y, light.intensityModel.z});
        light.classic.w = directional ? shading::MAX_LIGHT_RADIUS
                                      : shading::lightRadius(intensity, light.positionRange.w,
                                                             light.intensityModel.w > 0.5f,
                                                             glm::vec3(light.classic), cutoff);
    }
    return result;
}

std::vector<gl::ShaderDefine> Renderer::uploadLights(const LightSet& lights, const FrameSettings& settings,
                                                     FrameStats& stats) {
    // The types present choose the light-type variant (derived from the lights themselves, not the
    // set's flags).
    std::vector<GpuLight> upload = withRadii(lights, settings);
    bool types[3] = {false, false, false};
    bool classic = false;
    for (const GpuLight& light : upload) {
        const int type = static_cast<int>(light.directionType.w);
        if (type >= 0 && type < 3) types[type] = true;
        classic |= light.intensityModel.w > 0.5f && type != static_cast<int>(LightType::Directional);
    }
    // The shaders index the lights as texels of a buffer texture, which GL bounds (at least 65536 texels:
    // 13107 lights; llvmpipe allows 2^27).
    if (upload.size() * static_cast<std::size_t>(shading::LIGHT_TEXELS_PER_LIGHT) >
        static_cast<std::size_t>(maxLightTexels_))
        throw std::runtime_error(
            std::to_string(upload.size()) + " lights: more than this GL's buffer textures hold (" +
            std::to_string(maxLightTexels_ / shading::LIGHT_TEXELS_PER_LIGHT) + " lights)");
    if (!lightBuffer_ || lightBuffer_.size() < upload.size() * sizeof(GpuLight)) {
        lightBuffer_ = gl::Buffer::create(std::max<std::size_t>(upload.size(), 1) * sizeof(GpuLight), nullptr,
                                          GL_DYNAMIC_STORAGE_BIT);
        lightTexels_ =
            gl::Texture::createBuffer(GL_RGBA32F, lightBuffer_.name()); // light_loop.glsl's lightAt
    }
    if (!upload.empty())
        glNamedBufferSubData(lightBuffer_.name(), 0,
                             static_cast<GLsizeiptr>(upload.size() * sizeof(GpuLight)), upload.data());
    glBindTextureUnit(static_cast<GLuint>(shading::LIGHT_TEXELS_UNIT), lightTexels_.name());
    uploaded_ = std::move(upload);
    stats.lightsTotal = lights.lights.size();
    stats.lightsShaded = lights.lights.size();
    std::vector<gl::ShaderDefine> defines;
    addIf(defines, types[static_cast<int>(LightType::Directional)], "HAS_DIRECTIONAL");
    addIf(defines, types[static_cast<int>(LightType::Point)], "HAS_POINT");
    addIf(defines, types[static_cast<int>(LightType::Spot)], "HAS_SPOT");
    addIf(defines, classic, "HAS_CLASSIC");
    return defines;
}

bool Renderer::lightCullPass(const CameraView& view, const LightSet& lights, const FrameSettings& settings,
                             FrameStats& stats) {
    std::size_t local = 0;
    for (const GpuLight& light : lights.lights)
        local += static_cast<int>(light.directionType.w) != static_cast<int>(LightType::Directional);
    const bool tiled =
        lights.lights.size() <= static_cast<std::size_t>(shading::MAX_CULLED_LIGHTS) && local > 0 &&
        (settings.lightCulling == LightCulling::Tiled ||
         (settings.lightCulling == LightCulling::Auto && local >= AUTO_TILED_CULLING_MIN_LIGHTS));
    if (!tiled) return false;
    const int tile = shading::LIGHT_TILE_SIZE;
    tileCountX_ = (settings.width + tile - 1) / tile;
    tileCountY_ = (settings.height + tile - 1) / tile;
    const std::size_t tiles = static_cast<std::size_t>(tileCountX_) * static_cast<std::size_t>(tileCountY_);

    // Candidates per tile from the lights' projected spheres (CPU; docs/lights.md), one SSBO:
    // global count, global indices, tile offsets, tile indices.
    const LightBins bins = binLightsToTiles(uploaded_, view, settings.width, settings.height, tile);
    // A tile's list holds at most its candidates: the largest candidate count (capped at
    // MAX_LIGHTS_PER_TILE) sizes every list, so the lists take what this frame's lights need.
    std::size_t mostCandidates = 0;
    for (std::size_t t = 0; t + 1 < bins.offsets.size(); ++t)
        mostCandidates = std::max<std::size_t>(mostCandidates, bins.offsets[t + 1] - bins.offsets[t]);
    mostCandidates += bins.global.size();
    const int capacity = static_cast<int>(
        std::clamp<std::size_t>(mostCandidates, 1, static_cast<std::size_t>(shading::MAX_LIGHTS_PER_TILE)));
    const int stride = capacity + 2;
    tileStride_ = stride;
    tileCapacity_ = capacity;
    const std::size_t listBytes = tiles * static_cast<std::size_t>(stride) * sizeof(std::uint32_t);
    if (!tileLightBuffer_ || tileLightBuffer_.size() < listBytes)
        tileLightBuffer_ = gl::Buffer::create(listBytes, nullptr, 0);
    if (!tileStatsBuffer_ || tileStatsBuffer_.size() < tiles * 2 * sizeof(std::uint32_t))
        tileStatsBuffer_ = gl::Buffer::create(tiles * 2 * sizeof(std::uint32_t), nullptr, 0);
    std::vector<std::uint32_t> binData;
    binData.reserve(1 + bins.global.size() + bins.offsets.size() + bins.indices.size());
    binData.push_back(static_cast<std::uint32_t>(bins.global.size()));
    binData.insert(binData.end(), bins.global.begin(), bins.global.end());
    const int offsetsBase = static_cast<int>(binData.size());
    binData.insert(binData.end(), bins.offsets.begin(), bins.offsets.end());
    const int indicesBase = static_cast<int>(binData.size());
    binData.insert(binData.end(), bins.indices.begin(), bins.indices.end());
    const std::size_t binBytes = binData.size() * sizeof(std::uint32_t);
    if (!lightBinBuffer_ || lightBinBuffer_.size() < binBytes)
        lightBinBuffer_ = gl::Buffer::create(binBytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
    glNamedBufferSubData(lightBinBuffer_.name(), 0, static_cast<GLsizeiptr>(binBytes), binData.data());
    // Each light's sphere of influence, the one texel a candidate's test reads.
    std::vector<glm::vec4> spheres;
    spheres.reserve(uploaded_.size());
    for (const GpuLight& light : uploaded_) {
        const bool directional =
            static_cast<int>(light.directionType.w) == static_cast<int>(LightType::Directional);
        spheres.emplace_back(glm::vec3(light.positionRange), directional ? -1.0f : light.classic.w);
    }
    const std::size_t sphereBytes = std::max<std::size_t>(spheres.size(), 1) * sizeof(glm::vec4);
    if (!lightSphereBuffer_ || lightSphereBuffer_.size() < sphereBytes) {
        lightSphereBuffer_ = gl::Buffer::create(sphereBytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
        lightSphereTexels_ = gl::Texture::createBuffer(GL_RGBA32F, lightSphereBuffer_.name());
    }
    glNamedBufferSubData(lightSphereBuffer_.name(), 0,
                         static_cast<GLsizeiptr>(spheres.size() * sizeof(glm::vec4)), spheres.data());

    // The G-buffer's framebuffer stays bound: changing it would lose the timer query's start (llvmpipe).
    beginPass("light_cull");
    const gl::Program& cull = program("light_cull", {{GL_COMPUTE_SHADER, "light_cull.comp"}}, {}, stats);
    cull.set("uLightCount", static_cast<int>(lights.lights.size()));
    cull.set("uTileCountX", tileCountX_);
    cull.set("uTileStride", stride);
    cull.set("uTileCapacity", capacity);
    cull.set("uGlobalCount", static_cast<int>(bins.global.size()));
    cull.set("uOffsetsBase", offsetsBase);
    cull.set("uIndicesBase", indicesBase);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, lightBinBuffer_.name());
    glBindTextureUnit(static_cast<GLuint>(shading::LIGHT_SPHERES_UNIT), lightSphereTexels_.name());
    glBindTextureUnit(0, gbuffer_->depth.name()); // gbuffer_position.glsl reconstructs positions
    setPositionReconstruction(cull, view);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, tileLightBuffer_.name());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, tileStatsBuffer_.name());
    glUseProgram(cull.name());
    const int groupsX =
        (tileCountX_ + shading::LIGHT_CULL_TILES_PER_GROUP - 1) / shading::LIGHT_CULL_TILES_PER_GROUP;
    glDispatchCompute(static_cast<GLuint>(groupsX), static_cast<GLuint>(tileCountY_), 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    endPass(stats);
    tileStatsPending_ = true;
    stats.lightCulling = "tiled";
    return true;
}

void Renderer::collectTileStats(FrameStats& stats) {
    if (!tileStatsPending_) return;
    tileStatsPending_ = false;
    const std::size_t tiles = static_cast<std::size_t>(tileCountX_) * static_cast<std::size_t>(tileCountY_);
    std::vector<std::uint32_t> values(tiles * 2);
    glGetNamedBufferSubData(tileStatsBuffer_.name(), 0,
                            static_cast<GLsizeiptr>(values.size() * sizeof(std::uint32_t)), values.data());
    double weighted = 0.0, covered = 0.0;
    std::size_t maxCount = 0, overflowed = 0, shaded = 0;
    const auto capacity = static_cast<std::size_t>(tileCapacity_);
    for (std::size_t t = 0; t < tiles; ++t) {
        const std::size_t reached = values[2 * t], pixels = values[2 * t + 1];
        if (pixels == 0) continue;
        const std::size_t evaluated = std::min(reached, capacity);
        weighted += static_cast<double>(evaluated) * static_cast<double>(pixels);
        covered += static_cast<double>(pixels);
        maxCount = std::max(maxCount, evaluated);
        overflowed += reached > capacity;
        shaded = std::max(shaded, reached);
    }
    stats.lightsPerPixelMean = covered > 0.0 ? weighted / covered : 0.0;
    stats.lightsPerPixelMax = maxCount;
    stats.tilesOverflowed = overflowed;
}

void Renderer::lightingPass(const CameraView& view, const LightSet& lights, const FrameSettings& settings,
                            const GpuEnvironment* environment, FrameStats& stats) {
    const bool toDisplay = settings.output == Output::Display;
    std::vector<gl::ShaderDefine> lightDefines = uploadLights(lights, settings, stats);
    const bool tiled = lightCullPass(view, lights, settings, stats);
    if (!tiled) {
        // Every light is evaluated at every covered pixel.
        stats.lightsPerPixelMean = static_cast<double>(lights.lights.size());
        stats.lightsPerPixelMax = lights.lights.size();
    }
    const bool lightCount = settings.output == Output::AovImage; // the light-count AOV
    if (toDisplay) {
        gbuffer_->ensureDisplayTarget();
        glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_->displayPass.name());
    } else if (lightCount) {
        gbuffer_->ensureLinearTarget();
        glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_->linearPass.name());
    } else {
        gbuffer_->ensureRadianceTarget();
        glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_->radiancePass.name());
    }
    beginPass("lighting");

    std::vector<gl::ShaderDefine> defines;
    addIf(defines, gbuffer_->hasSpecular(), "HAS_SPECULAR_TARGET");
    addIf(defines, gbuffer_->hasEmission(), "HAS_EMISSION_TARGET");
    if (toDisplay) {
        const auto displayDefines = displayVariant(settings.tonemap);
        defines.insert(defines.end(), displayDefines.begin(), displayDefines.end());
    }
    if (environment) {
        const auto environmentDefines = environmentVariant(*environment);
        defines.insert(defines.end(), environmentDefines.begin(), environmentDefines.end());
        // Up to order 2 the nine coefficients come from screen_pass.vert as flat inputs, where they fit.
        addIf(defines, shFlatInputs_ && environment->shOrder() <= 2, "SH_FLAT_INPUTS");
    }
    defines.insert(defines.end(), lightDefines.begin(), lightDefines.end());
    addIf(defines, tiled, "TILED_CULLING");
    addFixedLightCount(defines, tiled, lights.lights.size());
    addIf(defines, lightCount, "LIGHT_COUNT");
    const gl::Program& lighting =
        program("lighting", {{GL_VERTEX_SHADER, "screen_pass.vert"}, {GL_FRAGMENT_SHADER, "lighting.frag"}},
                defines, stats);
    lighting.set("uLightCount", static_cast<int>(lights.lights.size()));
    if (tiled) {
        lighting.set("uTileCountX", tileCountX_);
        lighting.set("uTileStride", tileStride_);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, tileLightBuffer_.name());
    }
    lighting.set("uOrthographic", view.orthographic ? 1 : 0);
    lighting.set("uViewForward", view.forward());
    if (toDisplay) lighting.set("uExposureEv", settings.exposureEv);
    // Every pixel is written (background included), so the target needs no clear.
    glBindTextureUnit(0, gbuffer_->depth.name()); // gbuffer_position.glsl reconstructs positions
    setPositionReconstruction(lighting, view);
    glBindTextureUnit(1, gbuffer_->surface.name());
    glBindTextureUnit(2, gbuffer_->albedo.name());
    if (gbuffer_->hasSpecular()) glBindTextureUnit(3, gbuffer_->specular.name());
    if (gbuffer_->hasEmission()) glBindTextureUnit(4, gbuffer_->emission.name());
    if (environment) {
        bindEnvironmentResources(*environment);
        setEnvironmentUniforms(lighting, *environment, view);
    }
    glUseProgram(lighting.name());
    glBindVertexArray(emptyVertexArray_.name());
    glEnable(GL_FRAMEBUFFER_SRGB); // the display target's store applies the sRGB curve (GBuffer.h)
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_FRAMEBUFFER_SRGB);
    ++stats.drawCalls;
    endPass(stats);
}

glm::mat4 Renderer::clipToWorld(const CameraView& view) {
    return glm::mat4(glm::inverse(glm::dmat4(view.viewProjection())));
}

void Renderer::setPositionReconstruction(const gl::Program& program, const CameraView& view) const {
    program.set("uClipToWorld", clipToWorld(view));
    program.set("uPixelToNdc", glm::vec2(2.0f / static_cast<float>(gbuffer_->width()),
                                         2.0f / static_cast<float>(gbuffer_->height())));
}

std::vector<gl::ShaderDefine> Renderer::displayVariant(Tonemap tonemap) {
    std::vector<gl::ShaderDefine> defines = {{"OUTPUT_DISPLAY"}};
    addIf(defines, tonemap == Tonemap::PbrNeutral, "DISPLAY_PBR_NEUTRAL");
    addIf(defines, tonemap == Tonemap::Aces, "DISPLAY_ACES");
    return defines;
}

std::vector<gl::ShaderDefine> Renderer::environmentVariant(const GpuEnvironment& environment,
                                                           bool drawsBackground) {
    std::vector<gl::ShaderDefine> defines = {{"HAS_ENVIRONMENT"}};
    addIf(defines, drawsBackground && environment.settings().background != EnvironmentBackground::None,
          "ENV_BACKGROUND");
    addIf(defines, environment.stats().specularFromSh, "ENV_SPECULAR_SH");
    // The order compiled in: sh.glsl's loops unroll.
    defines.push_back({"SH_ORDER", std::to_string(environment.shOrder())});
    return defines;
}

void Renderer::bindEnvironmentResources(const GpuEnvironment& environment) {
    if (environment.stats().specularFromSh)
        glBindBufferBase(GL_UNIFORM_BUFFER, 2, environment.shRadianceBlock());
    else
        glBindTextureUnit(static_cast<GLuint>(shading::ENV_SPECULAR_UNIT), environment.specularCube());
    glBindTextureUnit(static_cast<GLuint>(shading::ENV_DFG_UNIT), environment.dfgTable());
    glBindBufferBase(GL_UNIFORM_BUFFER, 1, environment.shBlock());
}

void Renderer::setEnvironmentUniforms(const gl::Program& program, const GpuEnvironment& environment,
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

void Renderer::aovPass(const CameraView& view, Aov aov, FrameStats& stats) {
    gbuffer_->ensureLinearTarget();
    glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_->linearPass.name());
    beginPass("aov");
    std::vector<gl::ShaderDefine> defines;
    addIf(defines, gbuffer_->hasEmission(), "HAS_EMISSION_TARGET");
    const gl::Program& resolve = program(
        "aov", {{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "aov.frag"}}, defines, stats);
    resolve.set("uChannel", static_cast<int>(aov));
    resolve.set("uEyeWorld", glm::vec3(view.eye));
    resolve.set("uViewForward", view.forward());
    glBindTextureUnit(0, gbuffer_->depth.name()); // gbuffer_position.glsl reconstructs positions
    setPositionReconstruction(resolve, view);
    glBindTextureUnit(1, gbuffer_->surface.name());
    glBindTextureUnit(2, gbuffer_->albedo.name());
    if (gbuffer_->hasEmission()) glBindTextureUnit(4, gbuffer_->emission.name());
    glUseProgram(resolve.name());
    glBindVertexArray(emptyVertexArray_.name());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    ++stats.drawCalls;
    endPass(stats);
}

namespace {
// GL's first row is the bottom one; images are stored top row first. RGBA, 4 values a pixel.
template <typename T> void flipRows(std::vector<T>& pixels, int w, int h) {
    const std::size_t row = static_cast<std::size_t>(w) * 4;
    for (int y = 0; y < h / 2; ++y)
        std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         pixels.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * row));
}
} // namespace

std::vector<std::uint8_t> Renderer::readDisplay() const {
    const int w = gbuffer_->width(), h = gbuffer_->height();
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(gbuffer_->display.name(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      static_cast<GLsizei>(pixels.size()), pixels.data());
    flipRows(pixels, w, h);
    return pixels;
}

GLuint Renderer::outputTexture() const {
    if (!gbuffer_) return 0;
    switch (lastOutput_) {
    case Output::Display: return gbuffer_->display.name();
    case Output::AovImage: return gbuffer_->linearOutput.name();
    case Output::Radiance: return gbuffer_->radiance.name();
    }
    return 0;
}

std::vector<float> Renderer::readLinear() const {
    const int w = gbuffer_->width(), h = gbuffer_->height();
    const GLuint texture =
        lastOutput_ == Output::AovImage ? gbuffer_->linearOutput.name() : gbuffer_->radiance.name();
    std::vector<float> pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)),
                      pixels.data());
    flipRows(pixels, w, h);
    return pixels;
}

} // namespace nacre::render
