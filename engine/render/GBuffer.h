#pragma once
// The G-buffer's textures and framebuffer, sized to the frame and allocated only for what the
// scene needs (see shaders/include/gbuffer_layout.glsl and docs/pipeline.md).

#include "gl/Objects.h"
#include "render/FramePlan.h"

#include <cstddef>
#include <cstdint>

namespace nacre::render {

// Formats, and why:
//  position  none: reconstructed from the depth with the inverse view-projection
//            (gbuffer_position.glsl). A reversed-Z float depth keeps 2^-24 of the distance at every
//            distance, as an RGBA32F position target did, for 16 bytes a pixel less to write, clear and read.
//  The color targets are integer words (shaders/include/gbuffer_packing.glsl packs them): llvmpipe
//  fetches an integer texel without converting its format, where the unorm, sRGB and half-float
//  targets they replace cost 5-6 ms each to read at 1280x720 (docs/performance.md). Each quantity
//  keeps the precision its own target had:
//  surface   RGBA32UI, one texel a pixel for everything the lighting pass needs: octahedral normal in
//            2x16 bits (angular error at most 6.4e-5 rad over the sphere); roughness and metallic
//            unorm16 (1/65535 steps); base color sRGB-encoded in 3x8 bits (glTF's base color is an
//            8-bit sRGB quantity: its perceptual precision) and linear ambient occlusion in 8; the
//            depth's float bits (the lighting pass reads them here instead of the depth texture).
//  specular  RG32UI: dielectric F0 and specular weight, unorm16 (F0 is small, 0.04 typical: 8 bits
//            would quantize it by 10 %).
//  emission  RG32UI: emitted radiance as three half floats, clamped to the half-float maximum
//            (MAX_EMISSION_GBUFFER). A shared-exponent RGB9E5 word would be half the size but loses
//            a saturated emitter's weaker channels: 2^-10 of the strongest one, 1.6 8-bit steps of a
//            channel at 1 % of it (docs/performance.md).
//  coat      RG32UI, only with KHR_materials_clearcoat: the coat's octahedral normal (2x16 bits, as
//            the surface's) and its factor and perceptual roughness (unorm16 each).
//  sheen     R32UI, only with KHR_materials_sheen: the sheen color (3 x sRGB-encoded unorm8, as the base
//            color: glTF's sheen color textures are 8-bit sRGB) and its roughness (unorm8, as 8-bit
//            textures give it).
//  anisotropy RG32UI, only with KHR_materials_anisotropy: the anisotropy direction (octahedral, 2x16
//            bits, as the normal) and its strength (unorm16).
//  iridescence RG32UI, only with KHR_materials_iridescence: factor, film index and thickness (nm),
//            3 x half float.
//  ids       RG32UI, only in a frame that asks for --aov node or material (or keeps them): the glTF
//            node and material index of the drawn surface, as the draw's uniform gives them (the
//            default material's -1 as 0xFFFFFFFF); exact, nothing to filter.
//  radiance  RGBA32F: the lit image for linear output (EXR); a 10^5 lux sun beside a 0.01 cd candle
//            stays exact, and no fp16 overflow to Inf is possible. Allocated only for EXR output:
//            PNG output is tone mapped inside the lighting pass, straight into the 8-bit target.
//  display   SRGB8_ALPHA8, written with GL_FRAMEBUFFER_SRGB: the store applies the sRGB curve
//            (llvmpipe's encoder is within one 8-bit step of the exact IEC 61966-2-1 curve, which
//            DisplayTransformGLTest holds it to, and 3.5 ms cheaper at 1280x720 than the shader's).
//  depth     DEPTH_COMPONENT32F with reversed Z (near = 1, far = 0).
constexpr GLenum SURFACE_FORMAT = GL_RGBA32UI;
constexpr GLenum SPECULAR_FORMAT = GL_RG32UI;
constexpr GLenum EMISSION_FORMAT = GL_RG32UI;
constexpr GLenum COAT_FORMAT = GL_RG32UI;
constexpr GLenum SHEEN_FORMAT = GL_R32UI;
constexpr GLenum ANISOTROPY_FORMAT = GL_RG32UI;
constexpr GLenum IRIDESCENCE_FORMAT = GL_RG32UI;
constexpr GLenum IDS_FORMAT = GL_RG32UI;
constexpr GLenum RADIANCE_FORMAT = GL_RGBA32F;
constexpr GLenum DISPLAY_FORMAT = GL_SRGB8_ALPHA8;
// FXAA (PostAaPass): the luma it searches, in 16 bits (FXAA 3.11 keeps 8 in alpha; llvmpipe filters an
// 8-bit texture with 8-bit weights and results, 16 bits in float, which is also faster there), and its
// edge mask as a depth (1 at the pixels it filters, 0 elsewhere) that lets llvmpipe skip the blocks
// of the other pixels.
constexpr GLenum POST_LUMA_FORMAT = GL_R16;
constexpr GLenum POST_EDGES_FORMAT = GL_DEPTH_COMPONENT16;
// The sum of a supersampled image's frames (FramePlan::sumsSamples): exact for sums of 8-bit values
// and floats alike.
constexpr GLenum SAMPLE_SUM_FORMAT = GL_RGBA32F;
constexpr GLenum DEPTH_FORMAT = GL_DEPTH_COMPONENT32F;
// With stenciled light volumes only (LightCulling::Volumes): the same depth and an 8-bit stencil.
constexpr GLenum DEPTH_STENCIL_FORMAT = GL_DEPTH32F_STENCIL8;

// Bytes a pixel of a target format takes (Mesa stores DEPTH32F_STENCIL8 in 64 bits).
std::size_t bytesPerPixel(GLenum format);

// A frame target: one texture, its bytes added to a running total (the frame's memory, --json).
gl::Texture makeTarget(GLenum format, int width, int height, std::size_t& bytes);

// The G-buffer proper: what the geometry pass writes and the lighting, AOV and volume passes read.
// The output targets (display, radiance, AOV) are FrameTargets'.
class GBuffer {
  public:
    // targets: the plan's TargetBit set; its G-buffer bits decide which of these exist. Depth alone
    // (no color target) is the forward path's.
    GBuffer(int width, int height, std::uint32_t targets);

    int width() const { return width_; }
    int height() const { return height_; }
    // The G-buffer bits it was made for: a frame with other bits (or another size) needs a new one.
    std::uint32_t layout() const { return layout_; }
    bool hasSpecular() const { return static_cast<bool>(specular); }
    bool hasEmission() const { return static_cast<bool>(emission); }
    bool hasCoat() const { return static_cast<bool>(coat); }
    bool hasSheen() const { return static_cast<bool>(sheen); }
    bool hasAnisotropy() const { return static_cast<bool>(anisotropy); }
    bool hasIridescence() const { return static_cast<bool>(iridescence); }
    bool hasIds() const { return static_cast<bool>(ids); }
    bool hasStencil() const { return (layout_ & TARGET_STENCIL) != 0; }
    std::size_t bytes() const { return bytes_; }

    // The bits of a plan's targets that GBuffer holds.
    static std::uint32_t layoutOf(std::uint32_t targets);

    gl::Texture depth, surface, specular, emission, coat, sheen, anisotropy, iridescence, ids;
    // [ids], surface, [specular], [emission], [coat], [sheen], [anisotropy], [iridescence], depth (not
    // depth alone)
    gl::Framebuffer geometryPass;

  private:
    int width_, height_;
    std::uint32_t layout_;
    std::size_t bytes_ = 0;
};

} // namespace nacre::render
