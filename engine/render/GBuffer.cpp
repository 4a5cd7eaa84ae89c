#include "render/GBuffer.h"

#include "gl/GL.h"

#include <stdexcept>

namespace nacre::render {
namespace {
// Attachment points follow gbuffer_layout.glsl's output locations.
// Location 0 has no target: positions are reconstructed from the depth (gbuffer_position.glsl).
constexpr GLenum ATTACH_SURFACE = GL_COLOR_ATTACHMENT1;
constexpr GLenum ATTACH_ALBEDO = GL_COLOR_ATTACHMENT2;
constexpr GLenum ATTACH_SPECULAR = GL_COLOR_ATTACHMENT3;
constexpr GLenum ATTACH_EMISSION = GL_COLOR_ATTACHMENT4;

std::size_t bytesPerPixel(GLenum format) {
    switch (format) {
    case GL_RGBA32F:
        return 16;
    case GL_RGBA16:
    case GL_RGBA16F:
    case GL_DEPTH32F_STENCIL8: // 40 bits, stored in 64 by Mesa
        return 8;
    case GL_DEPTH_COMPONENT32F:
    case GL_SRGB8_ALPHA8:
    case GL_RGBA8:
        return 4;
    default:
        return 16;
    }
}
} // namespace

GBuffer::GBuffer(int width, int height, const SceneFeatures& features, bool depthStencil, bool depthOnly)
    : width_(width), height_(height), depthStencil_(depthStencil), depthOnly_(depthOnly) {
    auto make = [&](GLenum format) {
        bytes_ += bytesPerPixel(format) * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        return gl::Texture::create2D(format, width, height, 1);
    };
    depth = make(depthStencil ? DEPTH_STENCIL_FORMAT : DEPTH_FORMAT);
    if (depthOnly) return;
    surface = make(SURFACE_FORMAT);
    albedo = make(ALBEDO_FORMAT);
    if (features.specularTarget) specular = make(SPECULAR_FORMAT);
    if (features.emission) emission = make(EMISSION_FORMAT);

    geometryPass = gl::Framebuffer::create();
    glNamedFramebufferTexture(geometryPass.name(), ATTACH_SURFACE, surface.name(), 0);
    glNamedFramebufferTexture(geometryPass.name(), ATTACH_ALBEDO, albedo.name(), 0);
    if (specular) glNamedFramebufferTexture(geometryPass.name(), ATTACH_SPECULAR, specular.name(), 0);
    if (emission) glNamedFramebufferTexture(geometryPass.name(), ATTACH_EMISSION, emission.name(), 0);
    const GLenum depthAttachment = depthStencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    glNamedFramebufferTexture(geometryPass.name(), depthAttachment, depth.name(), 0);
    const GLenum drawBuffers[] = {GL_NONE, ATTACH_SURFACE, ATTACH_ALBEDO,
                                  specular ? ATTACH_SPECULAR : GL_NONE, emission ? ATTACH_EMISSION : GL_NONE};
    glNamedFramebufferDrawBuffers(geometryPass.name(), 5, drawBuffers);
    geometryPass.checkComplete("G-buffer");
}

gl::Framebuffer GBuffer::singleTarget(const gl::Texture& texture, const char* what) {
    gl::Framebuffer framebuffer = gl::Framebuffer::create();
    glNamedFramebufferTexture(framebuffer.name(), GL_COLOR_ATTACHMENT0, texture.name(), 0);
    framebuffer.checkComplete(what);
    return framebuffer;
}

void GBuffer::ensureDisplayTarget() {
    if (display) return;
    display = gl::Texture::create2D(DISPLAY_FORMAT, width_, height_, 1);
    bytes_ +=
        bytesPerPixel(DISPLAY_FORMAT) * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    displayPass = singleTarget(display, "display target");
}

void GBuffer::ensureRadianceTarget() {
    if (radiance) return;
    radiance = gl::Texture::create2D(RADIANCE_FORMAT, width_, height_, 1);
    bytes_ +=
        bytesPerPixel(RADIANCE_FORMAT) * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    radiancePass = singleTarget(radiance, "radiance target");
}

GLuint GBuffer::ensureForwardTarget(bool toDisplay) {
    if (toDisplay)
        ensureDisplayTarget();
    else
        ensureRadianceTarget();
    gl::Framebuffer& framebuffer = toDisplay ? forwardDisplayPass : forwardRadiancePass;
    if (!framebuffer) {
        framebuffer = gl::Framebuffer::create();
        glNamedFramebufferTexture(framebuffer.name(), GL_COLOR_ATTACHMENT0,
                                  (toDisplay ? display : radiance).name(), 0);
        glNamedFramebufferTexture(framebuffer.name(),
                                  depthStencil_ ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                  depth.name(), 0);
        framebuffer.checkComplete(toDisplay ? "forward display target" : "forward radiance target");
    }
    return framebuffer.name();
}

GLuint GBuffer::ensureDepthCopyTarget() {
    if (!depthCopy) {
        depthCopy = gl::Texture::create2D(GL_R32F, width_, height_, 1);
        bytes_ += 4 * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
        depthCopyPass = singleTarget(depthCopy, "depth copy target");
    }
    return depthCopyPass.name();
}

GLuint GBuffer::ensureVolumeTarget() {
    ensureRadianceTarget();
    if (!volumePass) {
        if (!depthStencil_) throw std::logic_error("light volumes need a G-buffer with a stencil");
        volumePass = gl::Framebuffer::create();
        glNamedFramebufferTexture(volumePass.name(), GL_COLOR_ATTACHMENT0, radiance.name(), 0);
        glNamedFramebufferTexture(volumePass.name(), GL_DEPTH_STENCIL_ATTACHMENT, depth.name(), 0);
        volumePass.checkComplete("light volume target");
    }
    return volumePass.name();
}

void GBuffer::ensureLinearTarget() {
    if (linearOutput) return;
    linearOutput = gl::Texture::create2D(RADIANCE_FORMAT, width_, height_, 1);
    bytes_ +=
        bytesPerPixel(RADIANCE_FORMAT) * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    linearPass = singleTarget(linearOutput, "AOV target");
}

} // namespace nacre::render
