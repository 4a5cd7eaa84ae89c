#ifndef NACRE_VECTORS_GLSL
#define NACRE_VECTORS_GLSL
// A unit vector perpendicular to the unit vector n, continuous except where it must not be
// (Duff et al. 2017, "Building an Orthonormal Basis, Revisited", JCGT 6(1)). CPU twin:
// engine/shading/Vectors.cpp (same text).

vec3 anyPerpendicular(vec3 n) {
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float b = n.x * n.y * a;
    return vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
}

#endif
