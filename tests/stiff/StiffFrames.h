#pragma once
// What the stiff-case tests share: a frame rendered the way nacre-shot renders it (linear radiance,
// the tone-mapped 8-bit display image, and every G-buffer AOV), the CPU twin of lighting.frag's loop
// fed with the G-buffer's own inputs, and the checks, written as functions of plain images so that
// StiffChecksTest can feed them doctored frames and prove that each one can fail.

#include "render/Renderer.h"
#include "shading/MaterialInputs.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace nacre::test {

struct Frame {
    int width = 0, height = 0;
    std::vector<float> radiance;       // RGBA32F, row 0 at the top (EXR output)
    std::vector<std::uint8_t> display; // RGBA8 after exposure 0, PBR Neutral and sRGB (PNG output)
    std::vector<float> position, normal, albedo, roughness, metallic, depth; // AOVs, RGBA32F
    render::CameraView view;
    render::LightSet lights;

    std::size_t at(int x, int y) const { return (static_cast<std::size_t>(y) * width + x) * 4; }
    bool covered(int x, int y) const { return position[at(x, y) + 3] > 0.0f; }
    glm::vec3 rgb(const std::vector<float>& image, int x, int y) const {
        const std::size_t i = at(x, y);
        return {image[i], image[i + 1], image[i + 2]};
    }
    glm::vec3 displayRgb(int x, int y) const { // in [0, 1]
        const std::size_t i = at(x, y);
        return glm::vec3(display[i], display[i + 1], display[i + 2]) / 255.0f;
    }
};

// Loads a glTF file as nacre-shot does (apps/common loadScene: normals, tangents, flattening), with
// its camera `camera` (default: the first), its lights (no default light: every stiff scene has
// some), and renders every output at width x height.
Frame renderFile(const std::filesystem::path& file, int width, int height, std::optional<int> camera = {});
// The same for a scene built in code.
Frame renderScene(const scene::Scene& scene, int width, int height);

// The G-buffer's material at a pixel (albedo, roughness and metallic AOVs; the stiff scenes have no
// KHR_materials_specular, so F0 is the default 0.04).
shading::MaterialInputs gbufferMaterial(const Frame& frame, int x, int y);

// lighting.frag's loop on the CPU (shading::brdfTimesCosine, inverseSquareAttenuation, ...), for the
// pixel's G-buffer inputs: camera-relative position = position AOV - eye, normal AOV, material.
glm::vec3 cpuRadiance(const Frame& frame, int x, int y);

// GPU radiance against cpuRadiance over every covered pixel.
struct TwinComparison {
    int covered = 0;
    int lit = 0;                       // covered pixels the CPU says receive light (max channel > 0)
    int nonFinite = 0;                 // NaN or infinite radiance anywhere (covered or not)
    int negative = 0;                  // radiance below 0 anywhere
    int blackHoles = 0;                // lit pixels whose GPU radiance is 0 (or below)
    float blackHoleMaxExpected = 0.0f; // the largest CPU radiance among them
    int outliers = 0;                  // lit pixels off by more than `tolerance` (relative)
    int wild = 0;                      // lit pixels off by more than a factor 2 either way
    double maxRelative = 0.0;          // largest relative difference over the lit pixels
    float maxExpected = 0.0f, maxMeasured = 0.0f;
    std::string worst; // where maxRelative was found, with both values
};
TwinComparison compareWithCpuTwin(const Frame& frame, double tolerance);

// Every pixel whose radiance is at least `radiance` in every channel must show at least `minimum`
// (0..1) in every channel of the display image: bright light saturates to white, never wraps to dark.
struct SaturationCheck {
    int bright = 0; // pixels at or above the radiance threshold
    int dark = 0;   // of those, the ones whose display value is below the minimum
    float darkest = 1.0f;
    std::string where;
};
SaturationCheck checkSaturation(const Frame& frame, float radiance, float minimum);

struct Brightest {
    int x = -1, y = -1;
    float value = 0.0f; // largest finite color channel of the radiance
};
Brightest brightest(const Frame& frame);

} // namespace nacre::test
