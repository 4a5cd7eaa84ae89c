#pragma once
// Every texture unit, image unit and buffer binding point the passes use, named once for both
// languages: shaders/include/constants.glsl (NACRE_CONSTANT: shading::MATERIAL_BASE_COLOR_UNIT,
// shading::TILE_LISTS_BINDING, ...) and shaders/include/gbuffer_layout.glsl (GBUFFER_DEPTH ...
// GBUFFER_EMISSION, included here as the shaders include it: plain #defines).

#include "../../shaders/include/gbuffer_layout.glsl"
#include "shading/Constants.h"

namespace nacre::render {

// glBindTextureUnit, glBindBufferBase and friends take GLuint; the constants are GLSL ints.
constexpr unsigned unit(int binding) {
    return static_cast<unsigned>(binding);
}

} // namespace nacre::render
