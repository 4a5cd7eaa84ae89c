#include "DracoDecoder.h"

#include "AccessorReader.h"
#include "DracoMesh.h"

#include <cstdint>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace nacre::scene::gltf {
namespace {

// Appends `bytes` as a new buffer, a buffer view over all of it and an accessor over that view;
// returns the accessor's index.
int appendAccessor(tinygltf::Model& model, std::vector<unsigned char> bytes, int componentType, int type,
                   bool normalized, std::size_t count) {
    tinygltf::BufferView view;
    view.buffer = static_cast<int>(model.buffers.size());
    view.byteOffset = 0;
    view.byteLength = bytes.size();
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes);
    model.buffers.push_back(std::move(buffer));
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model.bufferViews.size());
    model.bufferViews.push_back(std::move(view));
    accessor.byteOffset = 0;
    accessor.componentType = componentType;
    accessor.type = type;
    accessor.normalized = normalized;
    accessor.count = count;
    model.accessors.push_back(std::move(accessor));
    return static_cast<int>(model.accessors.size() - 1);
}

std::optional<DracoMesh::Component> dracoComponent(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return DracoMesh::Component::Float;
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return DracoMesh::Component::Int8;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return DracoMesh::Component::Uint8;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return DracoMesh::Component::Int16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return DracoMesh::Component::Uint16;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return DracoMesh::Component::Uint32;
    default:
        return std::nullopt;
    }
}

DracoMesh decodeMesh(const tinygltf::Model& model, int viewIndex, const std::string& where,
                     const LoadContext& context) {
    if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size())
        context.fail("bufferView " + std::to_string(viewIndex) + " out of range (" +
                         std::to_string(model.bufferViews.size()) + " buffer views)",
                     where + ".bufferView");
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(viewIndex)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
        context.fail("buffer view " + std::to_string(viewIndex) + " names no buffer", where + ".bufferView");
    const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    // 64-bit arithmetic: the sum of two declared sizes cannot wrap.
    const std::uint64_t end = static_cast<std::uint64_t>(view.byteOffset) + view.byteLength;
    if (end > data.size())
        context.fail("buffer view " + std::to_string(viewIndex) + " ends at byte " + std::to_string(end) +
                         " of a " + std::to_string(data.size()) + "-byte buffer",
                     where + ".bufferView");
    try {
        return DracoMesh(data.data() + view.byteOffset, view.byteLength);
    } catch (const std::runtime_error& error) {
        context.fail(std::string("cannot decode the Draco data: ") + error.what(), where);
    }
}

void decodePrimitive(tinygltf::Model& model, tinygltf::Primitive& primitive, const tinygltf::Value& extension,
                     const std::string& where, const LoadContext& context) {
    const tinygltf::Value& viewValue = extension.Get("bufferView");
    const tinygltf::Value& attributes = extension.Get("attributes");
    if (!viewValue.IsInt()) context.fail("the extension has no integer bufferView", where + ".bufferView");
    if (!attributes.IsObject()) context.fail("the extension has no attributes object", where + ".attributes");
    if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES &&
        primitive.mode != TINYGLTF_MODE_TRIANGLE_STRIP)
        context.fail("a Draco-compressed primitive must be TRIANGLES or TRIANGLE_STRIP, not mode " +
                         std::to_string(primitive.mode),
                     where);
    const DracoMesh mesh = decodeMesh(model, viewValue.GetNumberAsInt(), where, context);
    const std::size_t points = mesh.points();

    // The triangles, as UNSIGNED_INT indices (the extension decodes TRIANGLES and TRIANGLE_STRIP
    // primitives into triangle lists).
    const std::size_t faces = mesh.triangles();
    if (primitive.indices >= 0) {
        if (static_cast<std::size_t>(primitive.indices) >= model.accessors.size())
            context.fail("indices accessor " + std::to_string(primitive.indices) + " out of range", where);
        const std::size_t declared = model.accessors[static_cast<std::size_t>(primitive.indices)].count;
        if (declared != faces * 3)
            context.fail("Draco decoded " + std::to_string(faces) + " triangles (" +
                             std::to_string(faces * 3) + " indices) but the indices accessor declares " +
                             std::to_string(declared),
                         where);
    }
    std::vector<unsigned char> indexBytes(faces * 3 * sizeof(std::uint32_t));
    for (std::size_t f = 0; f < faces; ++f) {
        std::uint32_t corners[3];
        if (!mesh.triangle(f, corners))
            context.fail("Draco triangle " + std::to_string(f) + " names a point beyond the " +
                             std::to_string(points) + " it has",
                         where);
        std::memcpy(indexBytes.data() + f * sizeof(corners), corners, sizeof(corners));
    }

    // Each attribute the extension maps, under the name and accessor type the primitive gives it.
    for (const std::string& name : attributes.Keys()) {
        const std::string place = where + ".attributes." + name;
        const tinygltf::Value& id = attributes.Get(name);
        if (!id.IsInt() || id.GetNumberAsInt() < 0)
            context.fail("the Draco attribute id is not an integer", place);
        const auto named = primitive.attributes.find(name);
        if (named == primitive.attributes.end())
            context.fail("the primitive has no " + name + " accessor for the Draco attribute", place);
        if (named->second < 0 || static_cast<std::size_t>(named->second) >= model.accessors.size())
            context.fail(name + " accessor " + std::to_string(named->second) + " out of range", place);
        const tinygltf::Accessor declared = model.accessors[static_cast<std::size_t>(named->second)];
        const auto uniqueId = static_cast<std::uint32_t>(id.GetNumberAsInt());
        const int dracoComponents = mesh.components(uniqueId);
        if (dracoComponents == 0)
            context.fail("the Draco data has no attribute with id " + std::to_string(uniqueId), place);
        const int components = componentCount(declared.type);
        if (components == 0 || components > 4 || components != dracoComponents)
            context.fail("the Draco attribute has " + std::to_string(dracoComponents) +
                             " components, the accessor's type " + std::to_string(components),
                         place);
        if (declared.count != points)
            context.fail("Draco decoded " + std::to_string(points) + " vertices but the " + name +
                             " accessor declares " + std::to_string(declared.count),
                         place);
        const auto type = dracoComponent(declared.componentType);
        if (!type)
            context.fail("attribute " + name + " has component type " +
                             std::to_string(declared.componentType) + ", which no Draco attribute decodes to",
                         place);
        std::vector<unsigned char> bytes;
        if (!mesh.values(uniqueId, *type, components, bytes))
            context.fail("Draco cannot give attribute " + name + " as its accessor's component type", place);
        named->second = appendAccessor(model, std::move(bytes), declared.componentType, declared.type,
                                       declared.normalized, points);
    }
    primitive.indices = appendAccessor(model, std::move(indexBytes), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                       TINYGLTF_TYPE_SCALAR, false, faces * 3);
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.extensions.erase(DRACO_EXTENSION);
}

} // namespace

std::optional<std::string> dracoIndexViewsForTinygltf(std::string_view json) {
    if (json.find(DRACO_EXTENSION) == std::string_view::npos) return std::nullopt;
    nlohmann::json root = nlohmann::json::parse(json.begin(), json.end(), nullptr, false);
    if (root.is_discarded() || !root.contains("meshes") || !root["meshes"].is_array() ||
        !root.contains("accessors") || !root["accessors"].is_array())
        return std::nullopt; // the precheck has reported, or tinygltf will
    nlohmann::json& accessors = root["accessors"];
    bool changed = false;
    for (auto& mesh : root["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (auto& primitive : mesh["primitives"]) {
            if (!primitive.is_object() || !primitive.contains("indices") ||
                !primitive["indices"].is_number_unsigned())
                continue;
            const auto extensions = primitive.find("extensions");
            if (extensions == primitive.end() || !extensions->is_object()) continue;
            const auto draco = extensions->find(DRACO_EXTENSION);
            if (draco == extensions->end() || !draco->is_object() || !draco->contains("bufferView")) continue;
            const auto index = primitive["indices"].get<std::uint64_t>();
            if (index >= accessors.size() || !accessors[index].is_object() ||
                accessors[index].contains("bufferView"))
                continue;
            // Any valid view will do (DracoDecoder replaces the accessor); a bad index is left for
            // decodeDracoPrimitives to name.
            const nlohmann::json& view = (*draco)["bufferView"];
            const bool valid = view.is_number_unsigned() && root.contains("bufferViews") &&
                               root["bufferViews"].is_array() &&
                               view.get<std::uint64_t>() < root["bufferViews"].size();
            if (!valid && (!root.contains("bufferViews") || !root["bufferViews"].is_array() ||
                           root["bufferViews"].empty()))
                continue;
            accessors[index]["bufferView"] = valid ? view : nlohmann::json(0);
            changed = true;
        }
    }
    if (!changed) return std::nullopt;
    return root.dump();
}

std::size_t decodeDracoPrimitives(tinygltf::Model& model, const LoadContext& context) {
    std::size_t decoded = 0;
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        for (std::size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            tinygltf::Primitive& primitive = model.meshes[m].primitives[p];
            const auto extension = primitive.extensions.find(DRACO_EXTENSION);
            if (extension == primitive.extensions.end()) continue;
            const tinygltf::Value value = extension->second; // decodePrimitive erases the original
            decodePrimitive(model, primitive, value,
                            at("meshes", m) + "." + at("primitives", p) + ".extensions." + DRACO_EXTENSION,
                            context);
            ++decoded;
        }
    return decoded;
}

} // namespace nacre::scene::gltf
