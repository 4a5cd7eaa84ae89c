#include "gl/ShaderSource.h"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#ifndef NACRE_SHADER_SOURCE_DIR
#error "NACRE_SHADER_SOURCE_DIR must be defined by the build"
#endif

namespace nacre::gl {
namespace {

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ShaderSourceError(file.string() + ": cannot open shader file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct Assembler {
    std::filesystem::path root;
    AssembledSource out;
    std::set<std::filesystem::path> included;

    void append(const std::filesystem::path& file, int depth) {
        // 32 levels is far beyond any real nesting: a deeper chain is a cycle the guards missed.
        constexpr int MAX_INCLUDE_DEPTH = 32;
        if (depth > MAX_INCLUDE_DEPTH)
            throw ShaderSourceError(file.string() + ": includes nested too deeply");
        const auto canonical = std::filesystem::weakly_canonical(file);
        if (!included.insert(canonical).second) return;
        const int fileNumber = static_cast<int>(out.files.size());
        out.files.push_back(file);
        std::istringstream lines(readFile(file));
        static const std::regex includeLine(R"re(^\s*#\s*include\s+"([^"]+)"\s*$)re");
        std::string line;
        int lineNumber = 0;
        out.text += "#line 1 " + std::to_string(fileNumber) + "\n";
        while (std::getline(lines, line)) {
            ++lineNumber;
            std::smatch match;
            if (std::regex_match(line, match, includeLine)) {
                append(root / match[1].str(), depth + 1);
                out.text +=
                    "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileNumber) + "\n";
            } else {
                out.text += line;
                out.text += '\n';
            }
        }
    }
};

} // namespace

AssembledSource assembleShader(const std::filesystem::path& shaderRoot, const std::filesystem::path& file,
                               const std::vector<ShaderDefine>& defines) {
    Assembler assembler{shaderRoot, {}, {}};
    assembler.out.text = "#version 450 core\n";
    for (const auto& define : defines)
        assembler.out.text += "#define " + define.name + " " + define.value + "\n";
    // The single list of constants shared with C++ (shaders/include/constants.glsl) is written as
    // NACRE_CONSTANT(type, name, value) lines; in GLSL each becomes a const declaration.
    assembler.out.text += "#define NACRE_CONSTANT(type, name, value) const type name = value;\n";
    assembler.append(shaderRoot / file, 0);
    return std::move(assembler.out);
}

std::string AssembledSource::describeLocation(const std::string& compilerLog) const {
    // Mesa and glslang write "0:12(5): error" or "ERROR: 0:12: ..."; map the leading number to a file.
    static const std::regex location(R"((\d+):(\d+))");
    std::string result;
    std::istringstream lines(compilerLog);
    std::string line;
    while (std::getline(lines, line)) {
        std::smatch match;
        if (std::regex_search(line, match, location)) {
            const auto fileNumber = static_cast<std::size_t>(std::stoul(match[1].str()));
            if (fileNumber < files.size())
                line = match.prefix().str() + files[fileNumber].string() + ":" + match[2].str() +
                       match.suffix().str();
        }
        result += line + "\n";
    }
    return result;
}

std::filesystem::path defaultShaderRoot() {
    if (const char* override = std::getenv("NACRE_SHADER_DIR"); override && *override) return override;
    return NACRE_SHADER_SOURCE_DIR;
}

} // namespace nacre::gl
