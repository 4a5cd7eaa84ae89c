#include "render/GeometryPass.h"

#include "render/Bindings.h"
#include "render/MaterialBlock.h"
#include "render/ProgramVariants.h"

namespace nacre::render {
namespace {

// Where gbuffer.vert finds this draw's skin matrices and morph targets (DrawUploadPass put them).
void setMotion(const gl::Program& program, const Drawable& drawable, const GpuPrimitive& primitive,
               const DrawSlot& motion, GLuint skinMatrices, GLuint morphWeights) {
    if (!drawable.skinMatrices.empty())
        glBindBufferRange(GL_UNIFORM_BUFFER, unit(shading::SKIN_MATRICES_BLOCK), skinMatrices,
                          static_cast<GLintptr>(motion.skinBase) * static_cast<GLintptr>(sizeof(glm::mat4)),
                          static_cast<GLsizeiptr>(drawable.skinMatrices.size() * sizeof(glm::mat4)));
    if (drawable.morphWeights.empty()) return;
    const GpuMorphTargets& morph = primitive.morph;
    // The draw's range of the block: at least one vec4, whole vec4s (DrawUploadPass pads the list so).
    const std::size_t pairs = static_cast<std::size_t>(std::max(motion.morphCount, 1));
    glBindBufferRange(GL_UNIFORM_BUFFER, unit(shading::MORPH_WEIGHTS_BLOCK), morphWeights,
                      static_cast<GLintptr>(motion.morphBase) * static_cast<GLintptr>(sizeof(glm::vec2)),
                      static_cast<GLsizeiptr>((pairs + pairs % 2) * sizeof(glm::vec2)));
    program.set("uMorphCount", motion.morphCount);
    program.set("uMorphVertexCount", morph.vertexCount);
    program.set("uMorphTexels", morph.texels);
    program.set("uMorphNormalTexel", morph.normalTexel);
    program.set("uMorphTangentTexel", morph.tangentTexel);
    glBindTextureUnit(unit(shading::MORPH_DELTAS_UNIT), morph.deltas.name());
}

} // namespace

void GeometryPass::run(const FrameContext& frame) {
    const GLuint framebuffer = frame.gbuffer().geometryPass.name();
    frame.beginPass("gbuffer", framebuffer);
    // Only the depth is cleared: its clear value 0 marks the background, and every later pass reads the
    // color targets only where a surface was drawn (coveredPixelsOnly, FramePass.h), so clearing them
    // would be bandwidth for nothing.
    const float farDepth = 0.0f;
    glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &farDepth);
    drawGeometry(frame, nullptr);
    frame.endPass();
}

void drawGeometry(const FrameContext& frame, const ForwardDraw* forward) {
    const GpuScene& scene = frame.scene;
    const CameraView& view = frame.view;
    FrameStats& stats = frame.stats;
    // Writes to the forward path's SRGB8_ALPHA8 display are sRGB-encoded by the store; the G-buffer's
    // integer targets are not sRGB formats, which GL_FRAMEBUFFER_SRGB leaves alone.
    PipelineState state;
    state.depthTest = true;
    state.framebufferSrgb = true;

    // The visible drawables come in GpuScene's draw order, by program, then material: each program's
    // frame values are set, and each material's block and maps bound, once a frame.
    const auto primitiveOf = [&](const Drawable* d) -> const GpuPrimitive& {
        return scene.primitive(d->mesh, d->primitive);
    };

    const glm::mat4 viewProjection = view.viewProjection();
    const char* kind = forward ? (forward->unlit ? "unlit" : "forward") : "gbuffer";
    // Unlit lines and points lie over the lit frame: tested against its depth, never hiding what is
    // drawn after them at the same depth.
    state.depthWrite = !(forward && forward->unlit);
    const std::vector<gl::ShaderStage> stages = {{GL_VERTEX_SHADER, "gbuffer.vert"},
                                                 {GL_FRAGMENT_SHADER, "gbuffer.frag"}};
    // What this frame leaves out of the programs GpuScene chose at load: ambient occlusion darkens only
    // the environment's light (glTF 2.0 §3.9.3, "occlusionTexture": indirect lighting), so without an
    // environment its map is not sampled (one trilinear fetch a fragment: DamagedHelmet's G-buffer pass
    // 5 ms, docs/performance.md) and the G-buffer's occlusion byte holds 1.
    const VariantBits frameMask =
        frame.environment ? ~VariantBits{0} : ~variantBit("gbuffer", "OCCLUSION_MAP");
    const bool writesIds = !forward && frame.plan.hasTarget(TARGET_IDS);
    const gl::Program* program = nullptr;
    VariantBits programBits = 0;
    int boundMaterial = -2; // none yet (-1 is the default material)
    for (std::size_t v = 0; v < frame.visible.size(); ++v) {
        const Drawable* drawable = frame.visible[v];
        const GpuPrimitive& primitive = primitiveOf(drawable);
        if (primitive.unlit != (forward && forward->unlit)) continue; // the other pass's
        const VariantBits variantBits = drawable->variantBits & frameMask;
        if (!program || variantBits != programBits) {
            std::vector<gl::ShaderDefine> defines = variantDefines("gbuffer", variantBits);
            if (forward)
                defines.insert(defines.end(), forward->defines.begin(), forward->defines.end());
            else
                defines.insert(defines.end(), frame.plan.geometryDefines.begin(),
                               frame.plan.geometryDefines.end());
            program = &frame.program(kind, stages, defines);
            programBits = variantBits;
            boundMaterial = -2;
            // The frame's values, once per program.
            program->set("uViewProjection", viewProjection);
            if (forward) {
                program->set("uLightCount", static_cast<int>(frame.lights.all.size()));
                program->set("uOrthographic", view.orthographic ? 1 : 0);
                program->set("uViewForward", view.forward());
                if (forward->toDisplay) program->set("uExposureEv", frame.settings.exposureEv);
                if (frame.environment) setEnvironmentUniforms(*program, *frame.environment, view);
            }
            glUseProgram(program->name());
        }
        const scene::Material& material = scene.material(primitive.material);
        if (primitive.material != boundMaterial) {
            boundMaterial = primitive.material;
            glBindBufferBase(GL_UNIFORM_BUFFER, unit(shading::MATERIAL_BLOCK),
                             scene.materialBlock(primitive.material));
            const MaterialTextures& textures = scene.textures(primitive.material);
            const GLuint names[shading::MATERIAL_MAP_COUNT] = {
                textures.baseColor,       textures.metallicRoughness, textures.normal,
                textures.occlusion,       textures.emissive,          textures.specular,
                textures.specularColor,   textures.clearcoat,         textures.clearcoatRoughness,
                textures.clearcoatNormal, textures.sheenColor,        textures.sheenRoughness,
                textures.anisotropy,      textures.iridescence,       textures.iridescenceThickness};
            const auto maps = materialMaps(material);
            for (int slot = 0; slot < shading::MATERIAL_MAP_COUNT; ++slot) {
                if (names[slot] == 0) continue;
                glBindTextureUnit(unit(MATERIAL_UNITS[slot]), names[slot]);
                glBindSampler(unit(MATERIAL_UNITS[slot]),
                              scene.sampler(maps[static_cast<std::size_t>(slot)]->texture));
            }
        }

        if (writesIds)
            program->set("uIds", glm::uvec2(static_cast<std::uint32_t>(drawable->node),
                                            static_cast<std::uint32_t>(primitive.material)));
        // Model matrix relative to the eye, composed in double before the cast to float.
        program->set("uModelRelative", cameraRelative(drawable->world, view.eye));
        program->set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(glm::dmat3(drawable->world)))));
        const DrawSlot* slot = drawable->needsDrawData() ? &frame.resources.drawData.draws.at(v) : nullptr;
        if (slot && slot->instanceCount == 0) continue; // an instance its run's first draws
        if (drawable->moves())
            setMotion(*program, *drawable, primitive, *slot, frame.resources.drawData.skinMatrices.name(),
                      frame.resources.drawData.morphWeights.name());
        const GLsizei instances = slot ? slot->instanceCount : 1;
        if (drawable->instanceGroup >= 0) program->set("uInstanceBase", slot->instanceBase);

        // glTF 2.0 §3.9.6: single-sided materials cull back faces; a mirroring transform flips the
        // winding of front faces (§3.7.4).
        state.cull = material.doubleSided ? CullMode::None : CullMode::Back;
        state.frontFace = drawable->mirrored ? GL_CW : GL_CCW;
        frame.resources.state.apply(state);

        glBindVertexArray(primitive.vertexArray.name());
        if (primitive.indexed)
            glDrawElementsInstanced(primitive.drawMode, primitive.elementCount, GL_UNSIGNED_INT, nullptr,
                                    instances);
        else
            glDrawArraysInstanced(primitive.drawMode, 0, primitive.elementCount, instances);
        ++stats.drawCalls;
        if (primitive.drawMode == GL_TRIANGLES)
            stats.triangles +=
                static_cast<std::size_t>(primitive.elementCount) / 3 * static_cast<std::size_t>(instances);
    }
    frame.resources.state.apply(PipelineState{});
    for (int slot = 0; slot < shading::MATERIAL_MAP_COUNT; ++slot)
        glBindSampler(unit(MATERIAL_UNITS[slot]), 0);
}

} // namespace nacre::render
