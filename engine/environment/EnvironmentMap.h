#pragma once
// Distant lighting from an equirectangular HDR map (.hdr, .exr), the course's "Carte d'Environnement
// HDR". Direction convention (docs/environment.md), +Y up:
//   texel (x, y) of a W x H map, row 0 at the top, has center (u, v) = ((x + 0.5) / W, (y + 0.5) / H);
//   theta = pi v (from +Y), phi = 2 pi (u - 0.5);  direction = (sin theta cos phi, cos theta, sin theta sin
//   phi).
// So the image's center column looks down +X, u = 0.75 looks down +Z, u = 0.25 down -Z, its top row is up.
// This is the glTF Sample Viewer's panorama convention (u = 0.5 + atan2(z, x) / 2 pi, v = acos(y) / pi).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace nacre::environment {

class EnvironmentError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct SanitizeReport {
    std::size_t nan = 0, positiveInf = 0, negativeInf = 0, negative = 0;
    std::size_t total() const { return nan + positiveInf + negativeInf + negative; }
};

struct EnvironmentMap {
    std::string source;
    int width = 0, height = 0;
    std::vector<glm::vec3> texels; // linear radiance, row 0 at the top
    std::uint64_t contentHash = 0; // of the file's bytes (or of the texels for a map made in code)
    SanitizeReport sanitized;

    const glm::vec3& at(int x, int y) const {
        return texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
    }
};

// Reads an equirectangular map through OpenImageIO. NaN, -Inf and negative texels become 0 and +Inf
// the largest finite value of the map (a very bright texel stays the brightest), counted in
// `sanitized`. Throws EnvironmentError naming the file for an unreadable file or a map that is not
// 2:1 (within a texel), and before any texel is allocated for one of more than `maxPixels` texels (the
// apps pass --max-image-pixels: 8192^2 by default, a 11585x5792 map, about 1.6 GB of float texels
// in the two copies loading holds at once).
inline constexpr std::uint64_t DEFAULT_MAX_ENVIRONMENT_PIXELS = std::uint64_t{8192} * 8192;
EnvironmentMap loadEnvironmentMap(const std::filesystem::path& file,
                                  std::uint64_t maxPixels = DEFAULT_MAX_ENVIRONMENT_PIXELS);

// A map made in code (tests, generated assets); sanitized the same way.
EnvironmentMap environmentFromTexels(int width, int height, std::vector<glm::vec3> texels, std::string name);

glm::vec3 texelDirection(int x, int y, int width, int height);
glm::vec3 directionFromUv(float u, float v);
glm::vec2 uvFromDirection(const glm::vec3& direction);
// The exact solid angle of a texel of row y: (2 pi / W) (cos theta_top - cos theta_bottom).
double texelSolidAngle(int y, int width, int height);

// 64-bit FNV-1a: identifies a map's content for the preprocessing cache (not a security hash).
std::uint64_t fnv1a64(const void* data, std::size_t bytes, std::uint64_t seed = 1469598103934665603ull);

// Rotation of the environment about +Y by `degrees` (the map turns counter-clockwise seen from above).
glm::mat3 environmentRotation(float degrees);

} // namespace nacre::environment
