// Octahedral unit-vector encoding for the G-buffer (Cigolle et al. 2014, "A Survey of Efficient
// Representations for Independent Unit Vectors", JCGT 3(2), Listing 1). octEncode returns [-1, 1]^2
// (a UNORM target stores e * 0.5 + 0.5); octDecode clamps its input to [-1, 1]^2 and returns a unit
// vector; the zero vector encodes like (0, 0, -1). CPU twin: engine/shading/NormalEncoding.cpp.
#ifndef NACRE_NORMAL_ENCODING_GLSL
#define NACRE_NORMAL_ENCODING_GLSL

#ifndef NACRE_CONSTANTS_GLSL
#define NACRE_CONSTANTS_GLSL
#include "include/constants.glsl"
#endif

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

#endif  // NACRE_NORMAL_ENCODING_GLSL
