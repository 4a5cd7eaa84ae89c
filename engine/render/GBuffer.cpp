#include "render/GBuffer.h"

#include "gl/GL.h"
#include "render/Bindings.h"

namespace nacre::render {
namespace {
// Attachment points follow gbuffer_layout.glsl's output locations.
// Location 0 holds no position: positions are reconstructed from the depth (gbuffer_position.glsl); the
// ids target, when a frame asks for it, takes the location.
constexpr GLenum ATTACH_IDS = GL_COLOR_ATTACHMENT0 + GBUFFER_IDS;
constexpr GLenum ATTACH_SURFACE = GL_COLOR_ATTACHMENT0 + GBUFFER_SURFACE;
constexpr GLenum ATTACH_SPECULAR = GL_COLOR_ATTACHMENT0 + GBUFFER_SPECULAR;
constexpr GLenum ATTACH_EMISSION = GL_COLOR_ATTACHMENT0 + GBUFFER_EMISSION;
constexpr GLenum ATTACH_COAT = GL_COLOR_ATTACHMENT0 + GBUFFER_COAT;
constexpr GLenum ATTACH_SHEEN = GL_COLOR_ATTACHMENT0 + GBUFFER_SHEEN;
constexpr GLenum ATTACH_ANISOTROPY = GL_COLOR_ATTACHMENT0 + GBUFFER_ANISOTROPY;
constexpr GLenum ATTACH_IRIDESCENCE = GL_COLOR_ATTACHMENT0 + GBUFFER_IRIDESCENCE;
constexpr std::uint32_t GBUFFER_BITS = TARGET_DEPTH | TARGET_STENCIL | TARGET_SURFACE | TARGET_SPECULAR |
                                       TARGET_EMISSION | TARGET_COAT | TARGET_SHEEN | TARGET_ANISOTROPY |
                                       TARGET_IRIDESCENCE | TARGET_IDS;
} // namespace

std::size_t bytesPerPixel(GLenum format) {
    switch (format) {
    case GL_RGBA32F:
    case GL_RGBA32UI:
        return 16;
    case GL_RG32UI:
    case GL_RGBA16:
    case GL_RGBA16F:
    case GL_DEPTH32F_STENCIL8: // 40 bits, stored in 64 by Mesa
        return 8;
    case GL_DEPTH_COMPONENT32F:
    case GL_SRGB8_ALPHA8:
    case GL_RGBA8:
    case GL_R32F:
    case GL_R32UI:
        return 4;
    case GL_DEPTH_COMPONENT16:
    case GL_R16:
        return 2;
    default:
        return 16;
    }
}

gl::Texture makeTarget(GLenum format, int width, int height, std::size_t& bytes) {
    bytes += bytesPerPixel(format) * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    gl::Texture target = gl::Texture::create2D(format, width, height, 1);
    if (format == GL_RGBA32UI || format == GL_RG32UI || format == GL_R32UI) {
        // An integer texture is complete only with NEAREST filters (GL 4.5 §8.17); the default LINEAR
        // magnification filter would make every texelFetch of it return 0.
        glTextureParameteri(target.name(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(target.name(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    return target;
}

std::uint32_t GBuffer::layoutOf(std::uint32_t targets) {
    return targets & GBUFFER_BITS;
}

GBuffer::GBuffer(int width, int height, std::uint32_t targets)
    : width_(width), height_(height), layout_(layoutOf(targets)) {
    depth = makeTarget(hasStencil() ? DEPTH_STENCIL_FORMAT : DEPTH_FORMAT, width, height, bytes_);
    if (!(layout_ & TARGET_SURFACE)) return; // the forward path: depth only
    surface = makeTarget(SURFACE_FORMAT, width, height, bytes_);
    if (layout_ & TARGET_SPECULAR) specular = makeTarget(SPECULAR_FORMAT, width, height, bytes_);
    if (layout_ & TARGET_EMISSION) emission = makeTarget(EMISSION_FORMAT, width, height, bytes_);
    if (layout_ & TARGET_COAT) coat = makeTarget(COAT_FORMAT, width, height, bytes_);
    if (layout_ & TARGET_SHEEN) sheen = makeTarget(SHEEN_FORMAT, width, height, bytes_);
    if (layout_ & TARGET_ANISOTROPY) anisotropy = makeTarget(ANISOTROPY_FORMAT, width, height, bytes_);
    if (layout_ & TARGET_IRIDESCENCE) iridescence = makeTarget(IRIDESCENCE_FORMAT, width, height, bytes_);
    if (layout_ & TARGET_IDS) ids = makeTarget(IDS_FORMAT, width, height, bytes_);

    geometryPass = gl::Framebuffer::create();
    glNamedFramebufferTexture(geometryPass.name(), ATTACH_SURFACE, surface.name(), 0);
    if (specular) glNamedFramebufferTexture(geometryPass.name(), ATTACH_SPECULAR, specular.name(), 0);
    if (emission) glNamedFramebufferTexture(geometryPass.name(), ATTACH_EMISSION, emission.name(), 0);
    if (coat) glNamedFramebufferTexture(geometryPass.name(), ATTACH_COAT, coat.name(), 0);
    if (sheen) glNamedFramebufferTexture(geometryPass.name(), ATTACH_SHEEN, sheen.name(), 0);
    if (anisotropy) glNamedFramebufferTexture(geometryPass.name(), ATTACH_ANISOTROPY, anisotropy.name(), 0);
    if (iridescence)
        glNamedFramebufferTexture(geometryPass.name(), ATTACH_IRIDESCENCE, iridescence.name(), 0);
    if (ids) glNamedFramebufferTexture(geometryPass.name(), ATTACH_IDS, ids.name(), 0);
    const GLenum depthAttachment = hasStencil() ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    glNamedFramebufferTexture(geometryPass.name(), depthAttachment, depth.name(), 0);
    const GLenum drawBuffers[] = {ids ? ATTACH_IDS : GL_NONE,
                                  ATTACH_SURFACE,
                                  specular ? ATTACH_SPECULAR : GL_NONE,
                                  emission ? ATTACH_EMISSION : GL_NONE,
                                  coat ? ATTACH_COAT : GL_NONE,
                                  sheen ? ATTACH_SHEEN : GL_NONE,
                                  anisotropy ? ATTACH_ANISOTROPY : GL_NONE,
                                  iridescence ? ATTACH_IRIDESCENCE : GL_NONE};
    glNamedFramebufferDrawBuffers(geometryPass.name(), 8, drawBuffers);
    geometryPass.checkComplete("G-buffer");
}

} // namespace nacre::render
