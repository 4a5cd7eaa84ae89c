#pragma once
// Projection matrices. Two families:
//  - the course's matrices (OpenGL convention, right-handed view space looking down -z, clip depth
//    in [-1, 1]), kept as the reference the course derives and the tests check entry by entry;
//  - the matrices the renderer uses: REVERSED-Z, for glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and
//    a 32-bit float depth buffer (near -> depth 1, far -> depth 0). Float depth has most of its
//    precision near 0, where reversed-Z puts the far, badly-conditioned distances; the result is an
//    almost constant relative depth error over the whole range (Reed 2015, "Depth Precision
//    Visualized"; Lapidous & Jiao 1999).
// All matrices are glm column-major: m[column][row].

#include <glm/glm.hpp>
#include <optional>

namespace nacre::math {

// The course's perspective matrix (slide "Matrice de projection en perspective"): symmetric view
// volume, t = tan(fovY / 2), a = aspect = w / h.
//     | 1/(a t)  0     0              0           |
//     | 0        1/t   0              0           |
//     | 0        0    -(f+n)/(f-n)   -2fn/(f-n)   |
//     | 0        0    -1              0           |
// The slide's table swaps the last two entries of rows 2 and 3 (it prints -1 in row 2 and -2fn/(f-n)
// in row 3, column 3): that is a typo. w' must be -z (row 3 = (0, 0, -1, 0)) for the perspective
// divide to divide by the distance to the eye, and z' must carry the translation -2fn/(f-n) so that
// z = -n maps to -1 and z = -f to +1. This function builds the correct matrix.
glm::mat4 perspectiveCourse(float fovY, float aspect, float n, float f);

// The orthographic counterpart (the course names the orthographic projection but prints no matrix):
// the OpenGL glOrtho matrix (OpenGL 2.1 specification, §2.11.2), mapping the box
// [left, right] x [bottom, top] x [-n, -f] to the clip cube [-1, 1]^3.
glm::mat4 orthographicCourse(float left, float right, float bottom, float top, float n, float f);

// Reversed-Z perspective for glTF cameras (glTF 2.0 §3.10.2; the infinite form of Appendix "Projection
// Matrices", re-derived for a [0, 1] depth range with near at 1):
//     z_ndc = n / (f - n) + n f / ((f - n) d)   (d = -z_view, the distance along the view axis)
// so that d = n -> 1 and d = f -> 0. With far absent (glTF's zfar undefined), the limit f -> inf
// gives z_ndc = n / d: depth 0 exactly at infinity, and nothing is ever clipped by a far plane.
glm::mat4 perspectiveReversedZ(float fovY, float aspect, float near, std::optional<float> far);

// Reversed-Z perspective from a pinhole camera's intrinsics in OpenCV's convention (the Python
// module's cameras, docs/python.md): focal lengths fx, fy and principal point (cx, cy) in pixels of a
// width x height image, pixel (0, 0) the CENTER of the top-left pixel, u right and v down, so that a
// point (x, y, z) of OpenCV's camera frame (x right, y down, z forward) lands at
//     u = fx x / z + cx,   v = fy y / z + cy.
// The matrix works in the renderer's view space (x right, y up, looking down -z: x = X, y = -Y,
// z = -Z) and GL's window coordinates (origin at the bottom-left corner, pixel centers at +0.5), so
//     x_ndc = 2 (u + 1/2) / width - 1,   y_ndc = 1 - 2 (v + 1/2) / height,
// which with w = -Z = d gives m[0][0] = 2 fx / width, m[2][0] = 1 - 2 (cx + 1/2) / width,
// m[1][1] = 2 fy / height, m[2][1] = 2 (cy + 1/2) / height - 1; depth as perspectiveReversedZ's.
// cx = (width - 1) / 2 and fy = fx: the symmetric matrix of yfov = 2 atan(height / (2 fy)).
glm::mat4 perspectiveFromIntrinsics(double fx, double fy, double cx, double cy, int width, int height,
                                    float near, std::optional<float> far);

// Reversed-Z orthographic for glTF cameras (glTF 2.0 §3.10.3): xmag and ymag are the HALF extents of
// the view volume; depth is linear, d = near -> 1 and d = far -> 0.
glm::mat4 orthographicReversedZ(float xmag, float ymag, float near, float far);

} // namespace nacre::math
