#ifndef NACRE_CUBEMAP_GLSL
#define NACRE_CUBEMAP_GLSL
// The direction through the center of texel (x, y) of cube face `face` (GL's face order +X -X +Y -Y
// +Z -Z and its (s, t) axes, OpenGL 4.5 core §8.13 Table 8.19), and the equirectangular (u, v) of a
// direction (engine/environment/EnvironmentMap.h's convention: u = 0.5 + atan(z, x) / 2pi,
// v = acos(y) / pi, row 0 up).

vec3 cubeTexelDirection(int face, ivec2 texel, int size) {
    vec2 st = 2.0f * (vec2(texel) + 0.5f) / float(size) - 1.0f;
    float s = st.x, t = st.y;
    vec3 d;
    if (face == 0) d = vec3(1.0f, -t, -s);
    else if (face == 1) d = vec3(-1.0f, -t, s);
    else if (face == 2) d = vec3(s, 1.0f, t);
    else if (face == 3) d = vec3(s, -1.0f, -t);
    else if (face == 4) d = vec3(s, -t, 1.0f);
    else d = vec3(-s, -t, -1.0f);
    return normalize(d);
}

vec2 equirectUv(vec3 d) {
    return vec2(0.5f + atan(d.z, d.x) / (2.0f * PI), acos(clamp(d.y, -1.0f, 1.0f)) / PI);
}

#endif
