#ifndef NACRE_VECTORS_GLSL
#define NACRE_VECTORS_GLSL
// A unit vector perpendicular to the unit vector n, continuous except where it must not be
// (Duff et al. 2017, "Building an Orthonormal Basis, Revisited", JCGT 6(1)). CPU twin:
// nacre::shading::anyPerpendicular.
vec3 anyPerpendicular(vec3 n) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    return vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
}
#endif
