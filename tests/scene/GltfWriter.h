#pragma once
// Writes small glTF test files: a JSON document built with nlohmann::json, one binary buffer stored
// as a data: uri, an external .bin, or a GLB BIN chunk.

#include "scene/Gltf.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace nacre::test {

using Json = nlohmann::json;

// A fresh folder per test under NACRE_TEST_OUTPUT_DIR/scene/<suite>.<test>.
std::filesystem::path testFolder();

std::string base64(const std::vector<std::uint8_t>& bytes);
void writeFile(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes);
void writeFile(const std::filesystem::path& file, const std::string& text);

// A 2x1 RGBA PNG: red opaque, green with alpha 128.
std::vector<std::uint8_t> tinyPng();

enum class BufferStorage { DataUri, ExternalBin, Glb };

class GltfWriter {
  public:
    GltfWriter();

    Json document; // {"asset": {"version": "2.0"}} plus whatever a test adds

    // Appends bytes to the buffer (4-byte aligned) and adds a bufferView over them.
    int addView(const void* data, std::size_t size, int byteStride = 0);
    template <typename T> int addView(const std::vector<T>& values, int byteStride = 0) {
        return addView(values.data(), values.size() * sizeof(T), byteStride);
    }
    int addAccessor(int view, int componentType, int count, const std::string& type,
                    Json extra = Json::object());
    // A FLOAT accessor over `values` (type VEC3 etc.), in a view of its own.
    int addFloats(const std::vector<float>& values, const std::string& type);
    int addIndices(const std::vector<std::uint16_t>& indices);
    // A one-primitive mesh, a node showing it, and a scene 0 holding the node when none exists yet.
    int addMeshNode(Json primitive);
    void push(const std::string& array, Json element) { document[array].push_back(std::move(element)); }

    std::filesystem::path write(const std::filesystem::path& file,
                                BufferStorage storage = BufferStorage::DataUri);
    scene::Scene load(const std::filesystem::path& file, BufferStorage storage = BufferStorage::DataUri) {
        return scene::loadGltf(write(file, storage));
    }

    std::vector<std::uint8_t> bin;

  private:
    bool hasBuffer_ = false;
};

// A triangle primitive {POSITION} over 3 vertices of the unit right triangle.
Json trianglePrimitive(GltfWriter& writer);

// A GLB file's bytes from a JSON text and a BIN chunk (empty: none).
std::vector<std::uint8_t> makeGlb(const std::string& json, const std::vector<std::uint8_t>& bin);

// The LoadError message of loading `file`, or "" when it loads.
std::string loadErrorOf(const std::filesystem::path& file);

} // namespace nacre::test
