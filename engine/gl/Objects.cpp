#include "gl/Objects.h"

#include <sstream>
#include <stdexcept>

namespace nacre::gl {

Buffer Buffer::create(std::size_t bytes, const void* data, GLbitfield flags) {
    GLuint name = 0;
    glCreateBuffers(1, &name);
    Buffer buffer(name);
    // A zero-size store is an error in GL; one byte keeps "an empty list" representable.
    const std::size_t stored = bytes == 0 ? 1 : bytes;
    glNamedBufferStorage(name, static_cast<GLsizeiptr>(stored), bytes == 0 ? nullptr : data, flags);
    buffer.size_ = bytes;
    return buffer;
}

Texture Texture::create2D(GLenum internalFormat, int width, int height, int levels) {
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &name);
    glTextureStorage2D(name, levels, internalFormat, width, height);
    return Texture(name);
}

Texture Texture::createBuffer(GLenum internalFormat, GLuint buffer) {
    GLuint name = 0;
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &name);
    glTextureBuffer(name, internalFormat, buffer);
    return Texture(name);
}

Sampler Sampler::create() {
    GLuint name = 0;
    glCreateSamplers(1, &name);
    return Sampler(name);
}

Framebuffer Framebuffer::create() {
    GLuint name = 0;
    glCreateFramebuffers(1, &name);
    return Framebuffer(name);
}

void Framebuffer::checkComplete(const char* what) const {
    const GLenum status = glCheckNamedFramebufferStatus(name(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        std::ostringstream message;
        message << what << ": framebuffer incomplete (status 0x" << std::hex << status << ")";
        throw std::runtime_error(message.str());
    }
}

VertexArray VertexArray::create() {
    GLuint name = 0;
    glCreateVertexArrays(1, &name);
    return VertexArray(name);
}

Query Query::create(GLenum target) {
    GLuint name = 0;
    glCreateQueries(target, 1, &name);
    return Query(name);
}

} // namespace nacre::gl
