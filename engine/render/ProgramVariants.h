#pragma once
// The one table of every program's feature defines: shaders/Programs.cmake, which the build's glslang
// validation reads, and which CMake also writes out as render/ProgramTable.inc for C++ (the
// engine/render CMakeLists). The C++ names a feature through variantBit("gbuffer", "NORMAL_MAP"): a name
// the table lacks does not compile, so the two cannot drift apart.

#include "gl/ShaderSource.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace nacre::render {

struct ProgramTableRow {
    std::string_view program; // "gbuffer"
    std::string_view defines; // its feature defines, space-separated, in their order
};

inline constexpr ProgramTableRow PROGRAM_TABLE[] = {
#include "render/ProgramTable.inc"
};

// The row of a program; a consteval caller with an unknown name fails to compile.
constexpr const ProgramTableRow& programRow(std::string_view program) {
    for (const ProgramTableRow& row : PROGRAM_TABLE)
        if (row.program == program) return row;
    throw "program not in shaders/Programs.cmake";
}

// The n-th define of a row (empty past the last).
constexpr std::string_view nthDefine(std::string_view defines, int n) {
    std::size_t start = 0;
    for (int i = 0;; ++i) {
        while (start < defines.size() && defines[start] == ' ') ++start;
        if (start >= defines.size()) return {};
        std::size_t end = defines.find(' ', start);
        if (end == std::string_view::npos) end = defines.size();
        if (i == n) return defines.substr(start, end - start);
        start = end;
    }
}

// A program's variant key: one bit per feature define of its row (the G-buffer's has more than 32).
using VariantBits = std::uint64_t;
inline constexpr int MAX_VARIANT_DEFINES = 64;

// The bit of a feature define in its program's variant key: 1 << its place in the table's row.
consteval VariantBits variantBit(std::string_view program, std::string_view define) {
    const std::string_view defines = programRow(program).defines;
    for (int i = 0; i < MAX_VARIANT_DEFINES; ++i) {
        const std::string_view name = nthDefine(defines, i);
        if (name.empty()) break;
        if (name == define) return VariantBits{1} << i;
    }
    throw "define not in the program's row of shaders/Programs.cmake";
}

// The defines of a variant key, in the table's order.
std::vector<gl::ShaderDefine> variantDefines(std::string_view program, VariantBits bits);

} // namespace nacre::render
