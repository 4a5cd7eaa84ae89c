#pragma once
// GLSL's vocabulary in C++. The shading functions are written twice, in C++ (engine/shading) and in
// GLSL (shaders/include), and must read line for line the same; GLM spells GLSL's types and built-in
// functions (dot, clamp, mix, inversesqrt...) identically, so the .cpp files say
// `using namespace glm;` inside nacre::shading and use the GLSL names unqualified. Literals carry the
// f suffix in both languages (GLSL 4.50 accepts it): 0.5f is a float in C++, where 0.5 is a double.

#include <glm/glm.hpp>

namespace nacre::shading {

using glm::mat3;
using glm::uint;
using glm::uvec2;
using glm::uvec4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

} // namespace nacre::shading
