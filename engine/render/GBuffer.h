#pragma once
// The G-buffer's textures and framebuffers, sized to the frame and allocated only for what the
// scene needs (see shaders/include/gbuffer_layout.glsl and docs/pipeline.md).

#include "gl/Objects.h"
#include "render/GpuScene.h"

namespace nacre::render {

// Formats, and why:
//  position  RGBA32F: camera-relative positions keep full float precision near the eye, where it is
//            needed; 16-bit floats would lose millimetres at a few metres.
//  surface   RGBA16 (unorm): octahedral normal in 2x16 bits (angular error ~1e-4 rad, uniform over the
//            sphere), roughness and metallic with 1/65535 steps.
//  albedo    SRGB8_ALPHA8: base color is an 8-bit sRGB quantity in glTF; storing it sRGB-encoded keeps
//            its perceptual precision; alpha holds linear ambient occlusion.
//  specular  RGBA16: dielectric F0 is small (0.04 typical), 8 bits would quantize it by 10 %.
//  radiance  RGBA32F: light accumulation; a 10^5 lux sun beside a 0.01 cd candle stays exact, and no
//            fp16 overflow to Inf is possible. Emission is written here by the G-buffer pass.
//  depth     DEPTH_COMPONENT32F with reversed Z (near = 1, far = 0).
constexpr GLenum POSITION_FORMAT = GL_RGBA32F;
constexpr GLenum SURFACE_FORMAT = GL_RGBA16;
constexpr GLenum ALBEDO_FORMAT = GL_SRGB8_ALPHA8;
constexpr GLenum SPECULAR_FORMAT = GL_RGBA16;
constexpr GLenum RADIANCE_FORMAT = GL_RGBA32F;
constexpr GLenum DISPLAY_FORMAT = GL_RGBA8;
constexpr GLenum DEPTH_FORMAT = GL_DEPTH_COMPONENT32F;

class GBuffer {
public:
    GBuffer(int width, int height, const SceneFeatures& features);

    int width() const { return width_; }
    int height() const { return height_; }
    bool hasSpecular() const { return static_cast<bool>(specular); }
    bool writesEmission() const { return writesEmission_; }
    std::size_t bytes() const { return bytes_; }
    // The output targets exist only for the outputs a frame asks for (8-bit display, float AOV).
    void ensureDisplayTarget();
    void ensureLinearTarget();

    gl::Texture position, surface, albedo, specular, radiance, display, linearOutput, depth;
    gl::Framebuffer geometryPass;  // position, surface, albedo, [specular], [radiance], depth
    gl::Framebuffer lightingPass;  // radiance
    gl::Framebuffer displayPass;   // display (RGBA8)
    gl::Framebuffer linearPass;    // linearOutput (RGBA32F): AOVs

private:
    int width_, height_;
    bool writesEmission_;
    std::size_t bytes_ = 0;
};

}  // namespace nacre::render
