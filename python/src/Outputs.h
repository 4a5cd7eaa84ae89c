#pragma once
// The outputs Renderer.render can return, each a numpy array of one view, H x W [x C], rows top to
// bottom (docs/python.md has the table):
//   color        uint8   x4  the display image nacre-shot writes to a PNG (exposure, tone mapping, sRGB)
//   radiance     float32 x4  linear radiance, alpha the coverage (nacre-shot's EXR)
//   depth        float32     the distance along the view axis (metres); +inf on the background
//   instance     int32       the glTF node index (--aov node); -1 on the background
//   material     int32       the glTF material index (--aov material); -1 on the background and for
//                            the default material
//   light-count  float32     the lights the lighting pass evaluated (--aov light-count)
//   every other --aov name: float32, x3 for vectors (position, normal, albedo, ...), one channel for
//   scalars (roughness, metallic, sheen-roughness, anisotropy's strength); 0 on the background.

#include "render/FrameSettings.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nacre::python {

enum class OutputSource { Display, Radiance, Aov, LightCount };
enum class ElementType { UInt8, Float32, Int32 };

struct OutputKind {
    std::string name;
    OutputSource source;
    render::Aov aov = render::Aov::Position; // with Aov
    int channels;                            // 1: H x W; else H x W x channels
    ElementType type;
};

// The kind of an output name; nullopt for an unknown one.
std::optional<OutputKind> outputKind(const std::string& name);
// Every name, for messages and docs.
std::vector<std::string> outputNames();

// Elements allocated without being zeroed: every one is written by a frame before the array is
// returned (a batch of 200 640x480 color and depth views is 490 MB that would be cleared for nothing).
template <class T> struct Buffer {
    std::unique_ptr<T[]> data;
    std::size_t size = 0;
    void allocate(std::size_t n) {
        data.reset(new T[n]);
        size = n;
    }
};

// One output stacked over a batch of views: views x height x width x channels elements of `type`, in
// one of the three buffers.
struct OutputArray {
    OutputKind kind;
    int views = 0, height = 0, width = 0;
    Buffer<std::uint8_t> u8;
    Buffer<float> f32;
    Buffer<std::int32_t> i32;
    std::size_t viewElements() const {
        return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
               static_cast<std::size_t>(kind.channels);
    }
};

// In place, over one view's elements: a depth read back alone (R) becomes +inf where it is the
// background's clear value 0 (no drawn surface has depth 0: it lies beyond the near plane).
void backgroundDepthToInfinity(float* depth, std::size_t count);

// One view's pixels of `kind` into `out` at view `index`, from what a frame read back into a vector:
// RGBA8 display rows, or float rows of `channels` values a pixel (RGBA: light-count, an AOV frame's
// own image; R: ids read as floats).
void storeView(OutputArray& out, int index, const std::vector<std::uint8_t>* display,
               const std::vector<float>* values, int channels);

} // namespace nacre::python
