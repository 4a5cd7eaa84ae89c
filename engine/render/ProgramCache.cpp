#include "render/ProgramCache.h"

#include <algorithm>

namespace nacre::render {

std::string variantName(const std::string& kind, const std::vector<gl::ShaderDefine>& defines) {
    std::string name = kind;
    for (const auto& define : defines)
        name += "+" + define.name + (define.value == "1" ? "" : "=" + define.value);
    return name;
}

const gl::Program& ProgramCache::get(const std::string& kind, const std::vector<gl::ShaderStage>& stages,
                                     const std::vector<gl::ShaderDefine>& defines, FrameStats& stats) {
    const std::string name = variantName(kind, defines);
    if (std::find(stats.variants.begin(), stats.variants.end(), name) == stats.variants.end())
        stats.variants.push_back(name);
    auto found = programs_.find(name);
    if (found == programs_.end())
        found = programs_.emplace(name, gl::Program::build(shaderRoot_, stages, defines)).first;
    return found->second;
}

} // namespace nacre::render
