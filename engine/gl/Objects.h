#pragma once
// RAII for every GL object Nacre makes: each wrapper owns one name, deletes it in its destructor,
// moves but never copies. Creation uses the 4.5 direct-state-access entry points (glCreate*), so an
// object exists fully from construction and never needs binding to be edited.

#include "gl/GL.h"

#include <cstddef>
#include <span>
#include <utility>

namespace nacre::gl {

template <typename Traits> class Object {
  public:
    Object() = default;
    explicit Object(GLuint name) : name_(name) {}
    ~Object() { reset(); }
    Object(Object&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
    Object& operator=(Object&& other) noexcept {
        if (this != &other) {
            reset();
            name_ = std::exchange(other.name_, 0);
        }
        return *this;
    }
    Object(const Object&) = delete;
    Object& operator=(const Object&) = delete;

    GLuint name() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_ != 0) Traits::destroy(name_);
        name_ = 0;
    }

  private:
    GLuint name_ = 0;
};

namespace traits {
struct Buffer {
    static void destroy(GLuint n) { glDeleteBuffers(1, &n); }
};
struct Texture {
    static void destroy(GLuint n) { glDeleteTextures(1, &n); }
};
struct Sampler {
    static void destroy(GLuint n) { glDeleteSamplers(1, &n); }
};
struct Framebuffer {
    static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); }
};
struct VertexArray {
    static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); }
};
struct Query {
    static void destroy(GLuint n) { glDeleteQueries(1, &n); }
};
struct Shader {
    static void destroy(GLuint n) { glDeleteShader(n); }
};
struct Program {
    static void destroy(GLuint n) { glDeleteProgram(n); }
};
} // namespace traits

class Buffer : public Object<traits::Buffer> {
  public:
    Buffer() = default;
    // Immutable storage (glNamedBufferStorage) holding `bytes`, or zeros when data is null.
    static Buffer create(std::size_t bytes, const void* data, GLbitfield flags = 0);
    template <typename T> static Buffer fromSpan(std::span<const T> values, GLbitfield flags = 0) {
        return create(values.size_bytes(), values.data(), flags);
    }
    std::size_t size() const { return size_; }

  private:
    using Object::Object;
    std::size_t size_ = 0;
};

class Texture : public Object<traits::Texture> {
  public:
    using Object::Object;
    // Immutable 2D storage of `levels` mip levels.
    static Texture create2D(GLenum internalFormat, int width, int height, int levels = 1);
    // A buffer texture (GL_TEXTURE_BUFFER) over the whole of `buffer`, read as texels of `internalFormat`.
    static Texture createBuffer(GLenum internalFormat, GLuint buffer);
};

class Sampler : public Object<traits::Sampler> {
  public:
    using Object::Object;
    static Sampler create();
};

class Framebuffer : public Object<traits::Framebuffer> {
  public:
    using Object::Object;
    static Framebuffer create();
    // Throws std::runtime_error naming the status when the framebuffer is not complete.
    void checkComplete(const char* what) const;
};

class VertexArray : public Object<traits::VertexArray> {
  public:
    using Object::Object;
    static VertexArray create();
};

class Query : public Object<traits::Query> {
  public:
    using Object::Object;
    static Query create(GLenum target);
};

} // namespace nacre::gl
