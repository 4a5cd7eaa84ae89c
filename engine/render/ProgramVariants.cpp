#include "render/ProgramVariants.h"

#include <string>

namespace nacre::render {

std::vector<gl::ShaderDefine> variantDefines(std::string_view program, VariantBits bits) {
    std::vector<gl::ShaderDefine> defines;
    const std::string_view row = programRow(program).defines;
    for (int i = 0; i < MAX_VARIANT_DEFINES; ++i) {
        const std::string_view name = nthDefine(row, i);
        if (name.empty()) break;
        if (bits & (VariantBits{1} << i)) defines.push_back({std::string(name)});
    }
    return defines;
}

} // namespace nacre::render
