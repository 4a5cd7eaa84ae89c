#pragma once
// The exact area of a convex polygon inside each pixel of an image: the reference anti-aliasing is
// measured against (docs/antialiasing.md). A pixel's box-filtered value of a white polygon on black is
// this area; a supersampled image estimates it from its samples.
//
// Pixel (x, y) is the unit square [x, x + 1] x [y, y + 1] in image coordinates (x right, y down
// the rows, as image files store them); its area inside the polygon comes from clipping the polygon
// against the square's four edges (Sutherland and Hodgman 1974) and the shoelace formula.

#include <glm/glm.hpp>
#include <vector>

namespace nacre::math {

// The signed area of a polygon (shoelace formula): positive when its vertices run counter-clockwise
// in a frame whose y points up (clockwise as seen with y down).
double signedArea(const std::vector<glm::dvec2>& polygon);

// The area of the convex `polygon` (either winding) inside the axis-aligned box [lo, hi].
double convexAreaInBox(const std::vector<glm::dvec2>& polygon, const glm::dvec2& lo, const glm::dvec2& hi);

// Each pixel's covered fraction in [0, 1], row by row from the top: width * height values.
std::vector<double> convexPolygonCoverage(const std::vector<glm::dvec2>& polygon, int width, int height);

// A clip-space point (OpenGL's, y up) in the image coordinates above, for a width x height viewport.
glm::dvec2 clipToImage(const glm::dvec4& clip, int width, int height);

} // namespace nacre::math
