#include "MeshoptDecoder.h"

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>
#include <vector>

namespace nacre::scene::gltf {

std::optional<std::string> meshoptFallbacksForTinygltf(std::string_view json) {
    if (json.find(MESHOPT_EXTENSION) == std::string_view::npos) return std::nullopt;
    nlohmann::json root = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (root.is_discarded() || !root.contains("buffers") || !root["buffers"].is_array()) return std::nullopt;
    bool changed = false;
    for (auto& buffer : root["buffers"]) {
        if (!buffer.is_object() || buffer.contains("uri")) continue;
        const auto extensions = buffer.find("extensions");
        if (extensions == buffer.end() || !extensions->is_object() ||
            !extensions->contains(MESHOPT_EXTENSION))
            continue;
        // tinygltf cannot decode an empty data uri: four zero bytes stand in for the buffer.
        buffer["uri"] = "data:application/octet-stream;base64,AAAAAA==";
        buffer["byteLength"] = 4;
        changed = true;
    }
    if (!changed) return std::nullopt;
    return root.dump();
}

namespace {

int intOr(const tinygltf::Value& object, const char* key, int fallback) {
    const tinygltf::Value& value = object.Get(key);
    return value.IsNumber() || value.IsInt() ? value.GetNumberAsInt() : fallback;
}

std::string stringOr(const tinygltf::Value& object, const char* key, const char* fallback) {
    const tinygltf::Value& value = object.Get(key);
    return value.IsString() ? value.Get<std::string>() : fallback;
}

void decodeView(tinygltf::Model& model, std::size_t viewIndex, const tinygltf::Value& extension,
                const std::string& where, const LoadContext& context) {
    const int source = intOr(extension, "buffer", -1);
    const int byteOffset = intOr(extension, "byteOffset", 0);
    const int byteLength = intOr(extension, "byteLength", -1);
    const int byteStride = intOr(extension, "byteStride", -1);
    const int count = intOr(extension, "count", -1);
    const std::string mode = stringOr(extension, "mode", "");
    const std::string filter = stringOr(extension, "filter", "NONE");
    if (source < 0 || static_cast<std::size_t>(source) >= model.buffers.size())
        context.fail("buffer " + std::to_string(source) + " out of range (" +
                         std::to_string(model.buffers.size()) + " buffers)",
                     where + ".buffer");
    if (byteOffset < 0 || byteLength < 0 || byteStride <= 0 || count < 0)
        context.fail("byteOffset, byteLength, byteStride and count must be given and not negative", where);
    const auto& data = model.buffers[static_cast<std::size_t>(source)].data;
    const std::uint64_t end = static_cast<std::uint64_t>(byteOffset) + static_cast<std::uint64_t>(byteLength);
    if (end > data.size())
        context.fail("the compressed bytes end at byte " + std::to_string(end) + " of a " +
                         std::to_string(data.size()) + "-byte buffer",
                     where);
    const std::uint64_t decodedBytes =
        static_cast<std::uint64_t>(count) * static_cast<std::uint64_t>(byteStride);
    if (decodedBytes > MAX_MESHOPT_VIEW_BYTES)
        context.fail("the view would decode to " + std::to_string(decodedBytes) +
                         " bytes, over the limit of " + std::to_string(MAX_MESHOPT_VIEW_BYTES),
                     where);
    tinygltf::BufferView& view = model.bufferViews[viewIndex];
    if (decodedBytes > view.byteLength)
        context.fail("count * byteStride (" + std::to_string(decodedBytes) +
                         ") exceeds the view's byteLength " + std::to_string(view.byteLength),
                     where);

    std::vector<unsigned char> decoded(static_cast<std::size_t>(decodedBytes));
    const unsigned char* compressed = data.data() + byteOffset;
    int status = 0;
    if (mode == "ATTRIBUTES") {
        if (byteStride % 4 != 0 || byteStride > 256)
            context.fail("ATTRIBUTES needs a byteStride that is a multiple of 4, at most 256, not " +
                             std::to_string(byteStride),
                         where);
        status = meshopt_decodeVertexBuffer(decoded.data(), static_cast<std::size_t>(count),
                                            static_cast<std::size_t>(byteStride), compressed,
                                            static_cast<std::size_t>(byteLength));
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (byteStride != 2 && byteStride != 4)
            context.fail(mode + " needs a byteStride of 2 or 4, not " + std::to_string(byteStride), where);
        if (mode == "TRIANGLES" && count % 3 != 0)
            context.fail("TRIANGLES needs a count that is a multiple of 3, not " + std::to_string(count),
                         where);
        status = mode == "TRIANGLES"
                     ? meshopt_decodeIndexBuffer(decoded.data(), static_cast<std::size_t>(count),
                                                 static_cast<std::size_t>(byteStride), compressed,
                                                 static_cast<std::size_t>(byteLength))
                     : meshopt_decodeIndexSequence(decoded.data(), static_cast<std::size_t>(count),
                                                   static_cast<std::size_t>(byteStride), compressed,
                                                   static_cast<std::size_t>(byteLength));
    } else {
        context.fail("unknown mode \"" + mode + "\" (ATTRIBUTES, TRIANGLES or INDICES)", where + ".mode");
    }
    if (status != 0)
        context.fail("cannot decode the compressed " + mode + " (meshoptimizer error " +
                         std::to_string(status) + ")",
                     where);

    if (filter == "OCTAHEDRAL") {
        if (mode != "ATTRIBUTES" || (byteStride != 4 && byteStride != 8))
            context.fail("OCTAHEDRAL needs ATTRIBUTES with a byteStride of 4 or 8", where + ".filter");
        meshopt_decodeFilterOct(decoded.data(), static_cast<std::size_t>(count),
                                static_cast<std::size_t>(byteStride));
    } else if (filter == "QUATERNION") {
        if (mode != "ATTRIBUTES" || byteStride != 8)
            context.fail("QUATERNION needs ATTRIBUTES with a byteStride of 8", where + ".filter");
        meshopt_decodeFilterQuat(decoded.data(), static_cast<std::size_t>(count),
                                 static_cast<std::size_t>(byteStride));
    } else if (filter == "EXPONENTIAL") {
        if (mode != "ATTRIBUTES") context.fail("EXPONENTIAL needs ATTRIBUTES", where + ".filter");
        meshopt_decodeFilterExp(decoded.data(), static_cast<std::size_t>(count),
                                static_cast<std::size_t>(byteStride));
    } else if (filter != "NONE") {
        context.fail("unknown filter \"" + filter + "\" (NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL)",
                     where + ".filter");
    }

    // The view now reads its decoded bytes from a buffer of its own.
    tinygltf::Buffer buffer;
    buffer.data = std::move(decoded);
    model.buffers.push_back(std::move(buffer));
    view.buffer = static_cast<int>(model.buffers.size() - 1);
    view.byteOffset = 0;
    view.byteLength = static_cast<std::size_t>(decodedBytes);
    view.extensions.erase(MESHOPT_EXTENSION);
}

} // namespace

std::size_t decodeMeshoptViews(tinygltf::Model& model, const LoadContext& context) {
    std::size_t decoded = 0;
    for (std::size_t v = 0; v < model.bufferViews.size(); ++v) {
        const auto extension = model.bufferViews[v].extensions.find(MESHOPT_EXTENSION);
        if (extension == model.bufferViews[v].extensions.end()) continue;
        const tinygltf::Value value = extension->second;
        decodeView(model, v, value, at("bufferViews", v) + ".extensions." + MESHOPT_EXTENSION, context);
        ++decoded;
    }
    return decoded;
}

} // namespace nacre::scene::gltf
