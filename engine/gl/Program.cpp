#include "gl/Program.h"

namespace nacre::gl {
namespace {

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

std::string programLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
    if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

std::string defineList(const std::vector<ShaderDefine>& defines) {
    std::string text;
    for (const auto& define : defines) text += (text.empty() ? "" : " ") + define.name;
    return text.empty() ? "(no defines)" : text;
}

} // namespace

Program Program::build(const std::filesystem::path& shaderRoot, const std::vector<ShaderStage>& stages,
                       const std::vector<ShaderDefine>& defines) {
    Program result;
    result.program_ = Object<traits::Program>(glCreateProgram());
    std::vector<Object<traits::Shader>> shaders;
    for (const auto& stage : stages) {
        const AssembledSource source = assembleShader(shaderRoot, stage.file, defines);
        Object<traits::Shader> shader(glCreateShader(stage.type));
        const char* text = source.text.c_str();
        glShaderSource(shader.name(), 1, &text, nullptr);
        glCompileShader(shader.name());
        GLint ok = GL_FALSE;
        glGetShaderiv(shader.name(), GL_COMPILE_STATUS, &ok);
        if (ok != GL_TRUE)
            throw ShaderCompileError((shaderRoot / stage.file).string() + ": compile failed with " +
                                     defineList(defines) + ":\n" +
                                     source.describeLocation(shaderLog(shader.name())));
        glAttachShader(result.name(), shader.name());
        shaders.push_back(std::move(shader));
    }
    glLinkProgram(result.name());
    GLint linked = GL_FALSE;
    glGetProgramiv(result.name(), GL_LINK_STATUS, &linked);
    for (const auto& shader : shaders) glDetachShader(result.name(), shader.name());
    if (linked != GL_TRUE) {
        std::string files;
        for (const auto& stage : stages) files += (files.empty() ? "" : " + ") + stage.file.string();
        throw ShaderCompileError(files + ": link failed with " + defineList(defines) + ":\n" +
                                 programLog(result.name()));
    }
    return result;
}

GLint Program::uniform(const char* uniformName) const {
    auto found = locations_.find(uniformName);
    if (found != locations_.end()) return found->second;
    const GLint location = glGetUniformLocation(name(), uniformName);
    locations_.emplace(uniformName, location);
    return location;
}

} // namespace nacre::gl
