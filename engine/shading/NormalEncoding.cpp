#include "shading/NormalEncoding.h"

#include "shading/Constants.h"

namespace nacre::shading {

using namespace glm;

// Each body below is, character for character, the one in shaders/include/normal_encoding.glsl.

vec2 octSignNotZero(vec2 v) {
    return vec2(v.x >= 0.0f ? 1.0f : -1.0f, v.y >= 0.0f ? 1.0f : -1.0f);
}

vec2 octEncode(vec3 n) {
    float l1 = max(abs(n.x) + abs(n.y) + abs(n.z), MIN_OCT_L1_NORM);
    vec2 p = vec2(n.x, n.y) / l1;
    return n.z <= 0.0f ? (vec2(1.0f) - abs(vec2(p.y, p.x))) * octSignNotZero(p) : p;
}

vec3 octDecode(vec2 e) {
    e = clamp(e, vec2(-1.0f), vec2(1.0f));
    vec3 v = vec3(e.x, e.y, 1.0f - abs(e.x) - abs(e.y));
    if (v.z < 0.0f) {
        vec2 folded = (vec2(1.0f) - abs(vec2(v.y, v.x))) * octSignNotZero(vec2(v.x, v.y));
        v.x = folded.x;
        v.y = folded.y;
    }
    return normalize(v);
}

} // namespace nacre::shading
