#pragma once
// A linked GLSL program built from assembled sources, with its compiler and linker messages turned
// into exceptions that name the file and line.

#include "gl/Objects.h"
#include "gl/ShaderSource.h"

#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace nacre::gl {

class ShaderCompileError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ShaderStage {
    GLenum type; // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
    std::filesystem::path file;
};

class Program {
  public:
    Program() = default;
    // Assembles, compiles and links; throws ShaderCompileError with the compiler's message.
    static Program build(const std::filesystem::path& shaderRoot, const std::vector<ShaderStage>& stages,
                         const std::vector<ShaderDefine>& defines);

    GLuint name() const { return program_.name(); }
    explicit operator bool() const { return static_cast<bool>(program_); }
    GLint uniform(const char* uniformName) const; // -1 when the uniform was optimized away

    void set(const char* n, int v) const { glProgramUniform1i(name(), uniform(n), v); }
    void set(const char* n, float v) const { glProgramUniform1f(name(), uniform(n), v); }
    void set(const char* n, const glm::uvec2& v) const { glProgramUniform2uiv(name(), uniform(n), 1, &v.x); }
    void set(const char* n, const glm::vec2& v) const { glProgramUniform2fv(name(), uniform(n), 1, &v.x); }
    void set(const char* n, const glm::vec3& v) const { glProgramUniform3fv(name(), uniform(n), 1, &v.x); }
    void set(const char* n, const glm::vec4& v) const { glProgramUniform4fv(name(), uniform(n), 1, &v.x); }
    void set(const char* n, const glm::mat3& v) const {
        glProgramUniformMatrix3fv(name(), uniform(n), 1, GL_FALSE, &v[0][0]);
    }
    void set(const char* n, const glm::mat4& v) const {
        glProgramUniformMatrix4fv(name(), uniform(n), 1, GL_FALSE, &v[0][0]);
    }

  private:
    Object<traits::Program> program_;
    mutable std::unordered_map<std::string, GLint> locations_;
};

} // namespace nacre::gl
