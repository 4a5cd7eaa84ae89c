#pragma once
// GLSL source assembly: the `#version` line, the variant's `#define`s, and textual `#include "..."`
// resolution relative to the shader folder. Needs no GL context: the build uses it too (the
// nacre-shaderc tool) so that glslang validates exactly what the engine compiles.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nacre::gl {

class ShaderSourceError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ShaderDefine {
    std::string name;
    std::string value = "1";
};

// The source of one stage, ready to compile. `#include "path"` lines are replaced by the file's
// text (relative to `shaderRoot`), each file at most once per stage (every include is guarded, so
// repeated includes are dropped), with `#line` directives so that compiler messages point into the
// right file (GLSL #line takes a source-string number; the mapping is in `files`).
struct AssembledSource {
    std::string text;
    std::vector<std::filesystem::path> files; // source-string number -> file, for messages
    std::string describeLocation(const std::string& compilerLog) const; // replaces "0:12" by "file:12"
};

AssembledSource assembleShader(const std::filesystem::path& shaderRoot, const std::filesystem::path& file,
                               const std::vector<ShaderDefine>& defines);

// The folder holding Nacre's shaders: $NACRE_SHADER_DIR when set, else the source tree's shaders/.
std::filesystem::path defaultShaderRoot();

} // namespace nacre::gl
