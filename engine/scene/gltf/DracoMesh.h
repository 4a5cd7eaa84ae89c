#pragma once
// One Draco-compressed triangle mesh, decoded by Debian's libdraco behind a narrow interface.
//
// Why an interface of its own, in a shared library of its own (nacre_draco): Debian's libdraco.so
// exports the copies of tinygltf and stb_image that Draco's glTF tools bundle (52 tinygltf and 58
// stbi symbols, another tinygltf than Debian's libtinygltf.so, with another TinyGLTF layout). A
// program linking both binds tinygltf's functions to whichever library comes first, and a loader
// built against libtinygltf's header then corrupts its TinyGLTF object (seen: scene_tests freeing a
// stack address in ~TinyGLTF). nacre_draco links the static libdraco.a, takes only the decoder from
// it, and exports nothing but this class (-Wl,--exclude-libs,ALL, hidden visibility), so no other
// code can bind to Draco's bundled copies.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#define NACRE_DRACO_API __attribute__((visibility("default")))

namespace nacre::scene::gltf {

class NACRE_DRACO_API DracoMesh {
  public:
    // The value types an attribute can be converted to (glTF's component types).
    enum class Component { Float, Int8, Uint8, Int16, Uint16, Uint32 };

    // Decodes `size` bytes; throws std::runtime_error with Draco's message when they are not a
    // Draco triangle mesh (truncated or corrupted data, a point cloud).
    DracoMesh(const std::uint8_t* data, std::size_t size);
    ~DracoMesh();
    DracoMesh(DracoMesh&&) noexcept;
    DracoMesh& operator=(DracoMesh&&) noexcept;

    std::size_t points() const;
    std::size_t triangles() const;
    // The three point indices of triangle `t` (< triangles()), each checked < points(); false when one
    // is not.
    bool triangle(std::size_t t, std::uint32_t corners[3]) const;

    // The attribute with this unique id (the extension's "attributes" values): whether it exists, and
    // its component count (0 when it does not).
    int components(std::uint32_t uniqueId) const;
    // Every point's value, `components` of them, converted by Draco to `type` (integers to floats
    // normalized when the attribute is), as little-endian bytes; false when Draco cannot convert.
    bool values(std::uint32_t uniqueId, Component type, int components, std::vector<std::uint8_t>& out) const;

    // One quantization step of the attribute as the stream stores it (its range over 2^bits - 1), 0
    // when it is not quantized: decodes `data` again without the dequantization.
    static double quantizationStep(const std::uint8_t* data, std::size_t size, std::uint32_t uniqueId);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace nacre::scene::gltf
