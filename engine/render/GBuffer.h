#pragma once
// The G-buffer's textures and framebuffers, sized to the frame and allocated only for what the
// scene needs (see shaders/include/gbuffer_layout.glsl and docs/pipeline.md).

#include "gl/Objects.h"
#include "render/GpuScene.h"

namespace nacre::render {

// Formats, and why:
//  position  none: reconstructed from the depth with the inverse view-projection
//            (gbuffer_position.glsl). A reversed-Z float depth keeps 2^-24 of the distance at every
//            distance, as an RGBA32F position target did, for 16 bytes a pixel less to write, clear and read.
//  surface   RGBA16 (unorm): octahedral normal in 2x16 bits (angular error ~1e-4 rad, uniform over the
//            sphere), roughness and metallic with 1/65535 steps.
//  albedo    SRGB8_ALPHA8: base color is an 8-bit sRGB quantity in glTF; storing it sRGB-encoded keeps
//            its perceptual precision; alpha holds linear ambient occlusion.
//  specular  RGBA16: dielectric F0 is small (0.04 typical), 8 bits would quantize it by 10 %.
//  emission  RGBA16F: emitted radiance, clamped to the half-float maximum (MAX_EMISSION_GBUFFER).
//  radiance  RGBA32F: the lit image for linear output (EXR); a 10^5 lux sun beside a 0.01 cd candle
//            stays exact, and no fp16 overflow to Inf is possible. Allocated only for EXR output:
//            PNG output is tone mapped inside the lighting pass, straight into the 8-bit target.
//  display   SRGB8_ALPHA8, written with GL_FRAMEBUFFER_SRGB: the store applies the sRGB curve
//            (llvmpipe's encoder is within one 8-bit step of the exact IEC 61966-2-1 curve, which
//            DisplayTransformGLTest holds it to, and 3.5 ms cheaper at 1280x720 than the shader's).
//  depth     DEPTH_COMPONENT32F with reversed Z (near = 1, far = 0).
constexpr GLenum SURFACE_FORMAT = GL_RGBA16;
constexpr GLenum ALBEDO_FORMAT = GL_SRGB8_ALPHA8;
constexpr GLenum SPECULAR_FORMAT = GL_RGBA16;
constexpr GLenum EMISSION_FORMAT = GL_RGBA16F;
constexpr GLenum RADIANCE_FORMAT = GL_RGBA32F;
constexpr GLenum DISPLAY_FORMAT = GL_SRGB8_ALPHA8;
constexpr GLenum DEPTH_FORMAT = GL_DEPTH_COMPONENT32F;
// With stenciled light volumes only (LightCulling::Volumes): the same depth and an 8-bit stencil.
constexpr GLenum DEPTH_STENCIL_FORMAT = GL_DEPTH32F_STENCIL8;

class GBuffer {
  public:
    // depthOnly: the forward path's frame, which needs the depth buffer and an output target only.
    GBuffer(int width, int height, const SceneFeatures& features, bool depthStencil = false,
            bool depthOnly = false);

    int width() const { return width_; }
    int height() const { return height_; }
    bool hasSpecular() const { return static_cast<bool>(specular); }
    bool hasEmission() const { return static_cast<bool>(emission); }
    bool hasStencil() const { return depthStencil_; }
    bool depthOnly() const { return depthOnly_; }
    std::size_t bytes() const { return bytes_; }
    // The output targets exist only for the outputs a frame asks for (8-bit display, float AOV).
    void ensureDisplayTarget();
    void ensureRadianceTarget();
    void ensureLinearTarget();
    // The forward path's target: display (RGBA8) or radiance (RGBA32F) with the depth buffer.
    GLuint ensureForwardTarget(bool toDisplay);
    // Stenciled light volumes' target: radiance with the G-buffer's depth and stencil; and an R32F copy
    // of the depth for the volumes' shaders to read.
    GLuint ensureVolumeTarget();
    GLuint ensureDepthCopyTarget();

    gl::Texture surface, albedo, specular, emission, radiance, display, linearOutput, depth, depthCopy;
    gl::Framebuffer geometryPass;                            // surface, albedo, [specular], [emission], depth
    gl::Framebuffer radiancePass;                            // radiance (RGBA32F)
    gl::Framebuffer displayPass;                             // display (RGBA8)
    gl::Framebuffer linearPass;                              // linearOutput (RGBA32F): AOVs
    gl::Framebuffer forwardDisplayPass, forwardRadiancePass; // display or radiance, depth (forward path)
    gl::Framebuffer volumePass;                              // radiance, depth and stencil (light volumes)
    gl::Framebuffer depthCopyPass;                           // depthCopy (R32F, light volumes)

  private:
    gl::Framebuffer singleTarget(const gl::Texture& texture, const char* what);
    int width_, height_;
    bool depthStencil_ = false;
    bool depthOnly_ = false;
    std::size_t bytes_ = 0;
};

} // namespace nacre::render
