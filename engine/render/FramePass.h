#pragma once
// What every pass of the frame sees. A pass is one class in its own file (GeometryPass.cpp,
// LightingPass.cpp, ...) that owns its own GPU objects and runs once per frame whose plan lists it
// (FramePlan::passes), reading and writing what passIo() declares. Passes hand data to each other
// only through FrameResources (the targets, the light texels, the tile lists), never through the
// Renderer's members.

#include "gl/Objects.h"
#include "gl/Program.h"
#include "render/CameraView.h"
#include "render/FrameLights.h"
#include "render/FramePlan.h"
#include "render/FrameStats.h"
#include "render/FrameTargets.h"
#include "render/GBuffer.h"
#include "render/GpuEnvironment.h"
#include "render/GpuScene.h"
#include "render/PassTimer.h"
#include "render/PipelineState.h"
#include "render/ProgramCache.h"

#include <memory>
#include <vector>

namespace nacre::render {

// The lights as the shaders read them: RGBA32F texels over a light buffer (light_loop.glsl's lightAt),
// bound to LIGHT_TEXELS_UNIT. Written by LightUploadPass.
struct LightTexels {
    gl::Buffer buffer;
    gl::Texture texels;
};

// The tiles' light lists (light_cull.comp writes them, lighting.frag reads them): per tile `stride`
// uints (a header of TILE_LIST_HEADER_UINTS: count, covered pixels, 2 unused; then at most `capacity`
// light indices, padded to a multiple of 4), and per tile the statistics FrameStats reports.
struct TileLists {
    gl::Buffer lists, statistics;
    gl::Texture listTexels; // lists as RGBA32UI texels (TILE_LISTS_UNIT): how lighting.frag reads them
    int countX = 0, countY = 0;
    int stride = 2, capacity = 1;
    bool statisticsPending = false;
};

// Where one visible drawable's per-draw data sits in FrameDrawData's buffers (DrawUploadPass).
struct DrawSlot {
    int skinBase = 0;  // its first skin matrix
    int morphBase = 0; // its first (target, weight) pair
    int morphCount = 0;
    // EXT_mesh_gpu_instancing: the first of a run of visible instances of one node's primitive draws
    // them all (instanceCount of them, matrices from instanceBase); the others of the run are skipped
    // (instanceCount 0).
    int instanceBase = 0;
    int instanceCount = 1;
};

// The frame's per-draw data (DrawUploadPass writes it, gbuffer.vert reads it): camera-relative skin
// matrices (SKIN_MATRICES_BLOCK, a uniform block), active morph targets (MORPH_WEIGHTS_BLOCK, a uniform
// block) and camera-relative instance matrices (INSTANCE_MATRICES_BINDING), and per entry of the frame's
// visible list where its own are.
struct FrameDrawData {
    gl::Buffer skinMatrices, morphWeights, instanceMatrices;
    std::vector<DrawSlot> draws;
};

// What outlives a frame and the passes share.
struct FrameResources {
    explicit FrameResources(std::filesystem::path shaderRoot);

    std::unique_ptr<GBuffer> gbuffer;
    std::unique_ptr<FrameTargets> targets;  // borrows gbuffer's depth
    const GpuScene* gbufferScene = nullptr; // the scene the G-buffer was made for
    ProgramCache programs;
    PassTimer timer;
    PipelineStateCache state;
    gl::VertexArray emptyVertexArray; // full-screen passes draw a triangle from gl_VertexID
    LightTexels lights;
    TileLists tiles;
    FrameDrawData drawData;
    // The GL's limits, queried once.
    GLint maxLightTexels = 0;           // GL_MAX_TEXTURE_BUFFER_SIZE
    GLint uniformOffsetAlignment = 256; // GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT: each skin's block range
    bool shFlatInputs = false;          // screen_pass.vert can hand the SH coefficients over (SH_FLAT_INPUTS)
};

// One frame's inputs, its plan and what it accumulates.
struct FrameContext {
    const FramePlan& plan;
    const FrameSettings& settings;
    const GpuScene& scene;
    const CameraView& view;
    const FrameLights& lights;
    const GpuEnvironment* environment; // null: the frame has no environment
    const std::vector<const Drawable*>& visible;
    FrameResources& resources;
    FrameStats& stats;

    GBuffer& gbuffer() const { return *resources.gbuffer; }
    // The lights in the light texels: all of them, or the full-screen ones with light volumes.
    const std::vector<GpuLight>& uploadedLights() const {
        return plan.uploadsFullScreenLightsOnly ? lights.fullScreen : lights.all;
    }
    FrameTargets& targets() const { return *resources.targets; }
    const gl::Program& program(const std::string& kind, const std::vector<gl::ShaderStage>& stages,
                               const std::vector<gl::ShaderDefine>& defines) const {
        return resources.programs.get(kind, stages, defines, stats);
    }
    // Binds the pass's framebuffer, then starts its timer (PassTimer::begin says why in that order).
    void beginPass(const char* name, GLuint framebuffer) const;
    void endPass() const { resources.timer.end(stats); }
    // fullscreen.vert's (or screen_pass.vert's) one triangle over the viewport.
    void drawFullScreen() const;
};

class FramePass {
  public:
    virtual ~FramePass() = default;
    virtual void run(const FrameContext& frame) = 0;
};

// ---- What several passes do alike -----------------------------------------------------------------

// uClipToWorld (clip_to_world.glsl): the view-projection's inverse, computed in double.
glm::mat4 clipToWorld(const CameraView& view);
// uClipToWorld and uPixelToNdc of a program that reads positions (gbuffer_position.glsl).
void setPositionReconstruction(const gl::Program& program, const CameraView& view, int width, int height);
// The environment's textures and blocks (bound once a pass) and its uniforms for a program built with
// them (environment_light.glsl).
void bindEnvironmentResources(const GpuEnvironment& environment);
void setEnvironmentUniforms(const gl::Program& program, const GpuEnvironment& environment,
                            const CameraView& view);
// The G-buffer's targets a full-screen pass reads, on their GBUFFER_* units: the surface (its word w
// holds the depth, so no pass samples the depth texture it tests against), and the specular and
// emission targets where the pass reads them and the G-buffer has them.
void bindGBufferInputs(const GBuffer& gbuffer, bool specular, bool emission);
// What the layered materials' shading reads besides the G-buffer: KHR_materials_sheen's albedo table
// (SHEEN_ALBEDO_UNIT), when the scene has sheen. The lighting passes and the forward pass bind it.
void bindLayerResources(const GpuScene& scene);

// The state of a full-screen pass that shades only where a surface was drawn: its triangle lies at
// window depth 0 (the reversed-Z clear value), tested LESS against the G-buffer's depth, so llvmpipe's
// early depth test drops every background block before the shader runs (it would otherwise run the
// whole shader there, both sides of its background branch: DamagedHelmet's lighting pass cost
// 34 ms instead of 9, docs/performance.md). The pass clears its target first (clearColor) unless a
// background pass fills the background after it.
PipelineState coveredPixelsOnly();
// What a frame shows where no surface was drawn and no background pass draws: opaque black in the
// display, zero radiance and coverage in a radiance, AOV or kept radiance target (location 1).
void clearBackground(GLuint framebuffer, bool toDisplay, bool keepRadiance);
// `state` made to add its output to the sample sum (FramePlan::sumsSamples): blending GL_ONE, GL_ONE.
void addToSampleSum(PipelineState& state);

} // namespace nacre::render
