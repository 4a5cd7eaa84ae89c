#pragma once
// The shading constants shared with GLSL. The list itself lives in shaders/include/constants.glsl, the
// single source of truth for both languages: each line NACRE_CONSTANT(type, name, value) becomes a
// constexpr here (and a const in GLSL, by the shader loader's definition of the same macro).

namespace nacre::shading {

#define NACRE_CONSTANT(type, name, value) inline constexpr type name = value;
#include "../../shaders/include/constants.glsl"
#undef NACRE_CONSTANT

} // namespace nacre::shading
