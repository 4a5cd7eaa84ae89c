#include "render/GBuffer.h"

#include "gl/GL.h"

namespace nacre::render {
namespace {
// Attachment points follow gbuffer_layout.glsl's output locations.
constexpr GLenum ATTACH_POSITION = GL_COLOR_ATTACHMENT0;
constexpr GLenum ATTACH_SURFACE = GL_COLOR_ATTACHMENT1;
constexpr GLenum ATTACH_ALBEDO = GL_COLOR_ATTACHMENT2;
constexpr GLenum ATTACH_SPECULAR = GL_COLOR_ATTACHMENT3;
constexpr GLenum ATTACH_EMISSION = GL_COLOR_ATTACHMENT4;

std::size_t bytesPerPixel(GLenum format) {
    switch (format) {
    case GL_RGBA32F: return 16;
    case GL_RGBA16: return 8;
    case GL_DEPTH_COMPONENT32F:
    case GL_SRGB8_ALPHA8:
    case GL_RGBA8: return 4;
    default: return 16;
    }
}
}  // namespace

GBuffer::GBuffer(int width, int height, const SceneFeatures& features)
    : width_(width), height_(height), writesEmission_(features.emission) {
    auto make = [&](GLenum format) {
        bytes_ += bytesPerPixel(format) * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
        return gl::Texture::create2D(format, width, height, 1);
    };
    position = make(POSITION_FORMAT);
    surface = make(SURFACE_FORMAT);
    albedo = make(ALBEDO_FORMAT);
    if (features.specularTarget) specular = make(SPECULAR_FORMAT);
    radiance = make(RADIANCE_FORMAT);
    depth = make(DEPTH_FORMAT);

    geometryPass = gl::Framebuffer::create();
    glNamedFramebufferTexture(geometryPass.name(), ATTACH_POSITION, position.name(), 0);
    glNamedFramebufferTexture(geometryPass.name(), ATTACH_SURFACE, surface.name(), 0);
    glNamedFramebufferTexture(geometryPass.name(), ATTACH_ALBEDO, albedo.name(), 0);
    if (specular) glNamedFramebufferTexture(geometryPass.name(), ATTACH_SPECULAR, specular.name(), 0);
    if (writesEmission_) glNamedFramebufferTexture(geometryPass.name(), ATTACH_EMISSION, radiance.name(), 0);
    glNamedFramebufferTexture(geometryPass.name(), GL_DEPTH_ATTACHMENT, depth.name(), 0);
    const GLenum drawBuffers[] = {ATTACH_POSITION, ATTACH_SURFACE, ATTACH_ALBEDO,
                                  specular ? ATTACH_SPECULAR : GL_NONE,
                                  writesEmission_ ? ATTACH_EMISSION : GL_NONE};
    glNamedFramebufferDrawBuffers(geometryPass.name(), 5, drawBuffers);
    geometryPass.checkComplete("G-buffer");

    lightingPass = gl::Framebuffer::create();
    glNamedFramebufferTexture(lightingPass.name(), GL_COLOR_ATTACHMENT0, radiance.name(), 0);
    lightingPass.checkComplete("lighting target");
}

void GBuffer::ensureDisplayTarget() {
    if (display) return;
    display = gl::Texture::create2D(DISPLAY_FORMAT, width_, height_, 1);
    bytes_ += bytesPerPixel(DISPLAY_FORMAT) * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    displayPass = gl::Framebuffer::create();
    glNamedFramebufferTexture(displayPass.name(), GL_COLOR_ATTACHMENT0, display.name(), 0);
    displayPass.checkComplete("display target");
}

void GBuffer::ensureLinearTarget() {
    if (linearOutput) return;
    linearOutput = gl::Texture::create2D(RADIANCE_FORMAT, width_, height_, 1);
    bytes_ += bytesPerPixel(RADIANCE_FORMAT) * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    linearPass = gl::Framebuffer::create();
    glNamedFramebufferTexture(linearPass.name(), GL_COLOR_ATTACHMENT0, linearOutput.name(), 0);
    linearPass.checkComplete("AOV target");
}

}  // namespace nacre::render
