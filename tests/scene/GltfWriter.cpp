#include "GltfWriter.h"

#include <fstream>
#include <gtest/gtest.h>

namespace nacre::test {

std::filesystem::path testFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = std::string(info->test_suite_name()) + "." + info->name();
    const auto folder = std::filesystem::path(NACRE_TEST_OUTPUT_DIR) / "scene" / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string text;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t a = bytes[i];
        const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t triple = a << 16 | b << 8 | c;
        text += kAlphabet[triple >> 18 & 63];
        text += kAlphabet[triple >> 12 & 63];
        text += i + 1 < bytes.size() ? kAlphabet[triple >> 6 & 63] : '=';
        text += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
    }
    return text;
}

void writeFile(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
    std::ofstream stream(file, std::ios::binary);
    stream.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void writeFile(const std::filesystem::path& file, const std::string& text) {
    std::ofstream stream(file, std::ios::binary);
    stream << text;
}

std::vector<std::uint8_t> tinyPng() {
    // Generated once with zlib: IHDR 2x1 8-bit RGBA, pixels (255,0,0,255) (0,255,0,128).
    static const char kBase64[] =
        "iVBORw0KGgoAAAANSUhEUgAAAAIAAAABCAYAAAD0In+KAAAAD0lEQVR4nGP4z8DwHwgbABB5A359Y87XAAAAAElFTkSuQmCC";
    std::vector<std::uint8_t> bytes;
    std::uint32_t accumulator = 0;
    int bits = 0;
    for (const char* c = kBase64; *c && *c != '='; ++c) {
        const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        accumulator = accumulator << 6 | static_cast<std::uint32_t>(std::strchr(alphabet, *c) - alphabet);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            bytes.push_back(static_cast<std::uint8_t>(accumulator >> bits & 0xFF));
        }
    }
    return bytes;
}

GltfWriter::GltfWriter() {
    document = {{"asset", {{"version", "2.0"}}}};
}

int GltfWriter::addView(const void* data, std::size_t size, int byteStride) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + size);
    std::memcpy(bin.data() + offset, data, size);
    hasBuffer_ = true;
    Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
    if (byteStride != 0) view["byteStride"] = byteStride;
    push("bufferViews", view);
    return static_cast<int>(document["bufferViews"].size()) - 1;
}

int GltfWriter::addAccessor(int view, int componentType, int count, const std::string& type, Json extra) {
    Json accessor = {{"componentType", componentType}, {"count", count}, {"type", type}};
    if (view >= 0) accessor["bufferView"] = view;
    accessor.update(extra);
    push("accessors", accessor);
    return static_cast<int>(document["accessors"].size()) - 1;
}

int GltfWriter::addFloats(const std::vector<float>& values, const std::string& type) {
    const int components = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    return addAccessor(addView(values), 5126, static_cast<int>(values.size()) / components, type);
}

int GltfWriter::addIndices(const std::vector<std::uint16_t>& indices) {
    return addAccessor(addView(indices), 5123, static_cast<int>(indices.size()), "SCALAR");
}

int GltfWriter::addMeshNode(Json primitive) {
    push("meshes", {{"primitives", Json::array({primitive})}});
    const int mesh = static_cast<int>(document["meshes"].size()) - 1;
    push("nodes", {{"mesh", mesh}});
    const int node = static_cast<int>(document["nodes"].size()) - 1;
    if (!document.contains("scenes")) document["scenes"] = Json::array({{{"nodes", Json::array()}}});
    document["scenes"][0]["nodes"].push_back(node);
    return node;
}

std::filesystem::path GltfWriter::write(const std::filesystem::path& file, BufferStorage storage) {
    Json doc = document;
    if (hasBuffer_) {
        while (bin.size() % 4 != 0) bin.push_back(0);
        Json buffer = {{"byteLength", bin.size()}};
        if (storage == BufferStorage::DataUri)
            buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
        else if (storage == BufferStorage::ExternalBin) {
            buffer["uri"] = file.stem().string() + ".bin";
            writeFile(file.parent_path() / (file.stem().string() + ".bin"), bin);
        }
        doc["buffers"] = Json::array({buffer});
    }
    if (storage == BufferStorage::Glb)
        writeFile(file, makeGlb(doc.dump(), hasBuffer_ ? bin : std::vector<std::uint8_t>{}));
    else
        writeFile(file, doc.dump(2));
    return file;
}

Json trianglePrimitive(GltfWriter& writer) {
    return {{"attributes", {{"POSITION", writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")}}}};
}

std::vector<std::uint8_t> makeGlb(const std::string& json, const std::vector<std::uint8_t>& bin) {
    std::vector<std::uint8_t> glb;
    auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) glb.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    };
    std::string paddedJson = json;
    while (paddedJson.size() % 4 != 0) paddedJson += ' ';
    const std::uint32_t total = 12 + 8 + static_cast<std::uint32_t>(paddedJson.size()) +
                                (bin.empty() ? 0 : 8 + static_cast<std::uint32_t>(bin.size()));
    u32(0x46546C67), u32(2), u32(total);
    u32(static_cast<std::uint32_t>(paddedJson.size())), u32(0x4E4F534A);
    glb.insert(glb.end(), paddedJson.begin(), paddedJson.end());
    if (!bin.empty()) {
        u32(static_cast<std::uint32_t>(bin.size())), u32(0x004E4942);
        glb.insert(glb.end(), bin.begin(), bin.end());
    }
    return glb;
}

std::string loadErrorOf(const std::filesystem::path& file) {
    try {
        scene::loadGltf(file);
    } catch (const scene::LoadError& error) {
        return error.what();
    }
    return "";
}

} // namespace nacre::test
