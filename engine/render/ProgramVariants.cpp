#include "render/ProgramVariants.h"

#include <string>

namespace nacre::render {

std::vector<gl::ShaderDefine> variantDefines(std::string_view program, std::uint32_t bits) {
    std::vector<gl::ShaderDefine> defines;
    const std::string_view row = programRow(program).defines;
    for (int i = 0; i < 32; ++i) {
        const std::string_view name = nthDefine(row, i);
        if (name.empty()) break;
        if (bits & (1u << i)) defines.push_back({std::string(name)});
    }
    return defines;
}

} // namespace nacre::render
