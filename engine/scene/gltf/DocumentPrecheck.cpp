#include "DocumentPrecheck.h"

#include "UriConfinement.h"

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>

namespace nacre::scene::gltf {
namespace {

using Json = nlohmann::json;

constexpr std::array kSupportedExtensions = {
    std::string_view("KHR_lights_punctual"),
    std::string_view("KHR_materials_emissive_strength"),
    std::string_view("KHR_texture_transform"),
    std::string_view("KHR_materials_ior"),
    std::string_view("KHR_materials_specular"),
    std::string_view("KHR_materials_clearcoat"),   // Material::clearcoat*: the coat target (docs/pipeline.md)
    std::string_view("KHR_materials_sheen"),       // Material::sheen*: the sheen target (docs/pipeline.md)
    std::string_view("KHR_materials_anisotropy"),  // Material::anisotropy*: the anisotropy target
    std::string_view("KHR_materials_iridescence"), // Material::iridescence*: the iridescence target
    std::string_view("KHR_materials_variants"),    // Scene::materialVariants, scene/MaterialVariants.h
    std::string_view("KHR_materials_unlit"),       // Material::unlit: the base color is the radiance
    std::string_view("KHR_draco_mesh_compression"), // DracoDecoder.h, with Debian's libdraco
    std::string_view("EXT_meshopt_compression"),    // MeshoptDecoder.h, with Debian's libmeshoptimizer
    std::string_view("KHR_mesh_quantization"),      // integer attributes: AccessorReader converts them
    std::string_view("KHR_materials_pbrSpecularGlossiness"), // converted at load (SpecularGlossiness.h)
    std::string_view("EXT_mesh_gpu_instancing"), // one instanced draw (gltf/InstancingConverter.h)
    // Nacre's own (docs/displacement.md): applied at load by nacre_geometry.
    std::string_view("NACRE_materials_displacement"),
    std::string_view("NACRE_texture_procedural"),
};

const Json& arrayOrEmpty(const Json& root, const char* key, const LoadContext& context) {
    static const Json kEmpty = Json::array();
    const auto it = root.find(key);
    if (it == root.end()) return kEmpty;
    if (!it->is_array()) context.fail(std::string("'") + key + "' is not an array", key);
    return *it;
}

// A non-negative integer member, or `fallback` when absent.
std::uint64_t unsignedMember(const Json& object, const char* key, std::uint64_t fallback,
                             const LoadContext& context, const std::string& where) {
    const auto it = object.find(key);
    if (it == object.end()) return fallback;
    if (!it->is_number_unsigned()) // nlohmann stores every non-negative JSON integer as unsigned
        context.fail(std::string("'") + key + "' is not a non-negative integer", where);
    return it->get<std::uint64_t>();
}

void checkExtensions(const Json& root, LoadContext& context) {
    const Json& required = arrayOrEmpty(root, "extensionsRequired", context);
    for (std::size_t i = 0; i < required.size(); ++i) {
        if (!required[i].is_string())
            context.fail("extension name is not a string", at("extensionsRequired", i));
        const auto name = required[i].get<std::string>();
        if (!isSupportedExtension(name))
            context.fail("required extension " + name + " is not supported", at("extensionsRequired", i));
    }
    const Json& used = arrayOrEmpty(root, "extensionsUsed", context);
    for (std::size_t i = 0; i < used.size(); ++i) {
        if (!used[i].is_string()) context.fail("extension name is not a string", at("extensionsUsed", i));
        const auto name = used[i].get<std::string>();
        if (!isSupportedExtension(name))
            context.warn("optional extension " + name + " is not supported: ignored",
                         at("extensionsUsed", i));
    }
}

void checkUri(const Json& object, const std::string& where, const LoadContext& context) {
    const auto it = object.find("uri");
    if (it == object.end()) return;
    if (!it->is_string()) context.fail("uri is not a string", where + ".uri");
    const auto uri = it->get<std::string>();
    if (isDataUri(uri)) return;
    if (const auto violation = confinementViolation(percentDecode(uri)))
        context.fail("uri '" + uri + "' is refused: " + *violation, where + ".uri");
}

std::vector<std::uint64_t> checkBuffers(const Json& root, const LoadContext& context) {
    const Json& buffers = arrayOrEmpty(root, "buffers", context);
    std::vector<std::uint64_t> lengths;
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const std::string where = at("buffers", i);
        if (!buffers[i].is_object()) context.fail("not an object", where);
        if (!buffers[i].contains("byteLength")) context.fail("buffer has no byteLength", where);
        lengths.push_back(unsignedMember(buffers[i], "byteLength", 0, context, where));
        checkUri(buffers[i], where, context);
    }
    return lengths;
}

std::size_t checkBufferViews(const Json& root, const std::vector<std::uint64_t>& bufferLengths,
                             const LoadContext& context) {
    const Json& views = arrayOrEmpty(root, "bufferViews", context);
    for (std::size_t i = 0; i < views.size(); ++i) {
        const std::string where = at("bufferViews", i);
        const Json& view = views[i];
        if (!view.is_object()) context.fail("not an object", where);
        if (!view.contains("buffer")) context.fail("buffer view has no buffer", where);
        const std::uint64_t buffer = unsignedMember(view, "buffer", 0, context, where);
        if (buffer >= bufferLengths.size())
            context.fail("buffer index " + std::to_string(buffer) + " out of range (" +
                             std::to_string(bufferLengths.size()) + " buffers)",
                         where + ".buffer");
        const std::uint64_t offset = unsignedMember(view, "byteOffset", 0, context, where);
        if (!view.contains("byteLength")) context.fail("buffer view has no byteLength", where);
        const std::uint64_t length = unsignedMember(view, "byteLength", 0, context, where);
        if (length == 0) context.fail("byteLength is 0", where);
        const std::uint64_t bufferLength = bufferLengths[buffer];
        // offset + length <= bufferLength without overflow: compare against the remaining room.
        if (offset > bufferLength || length > bufferLength - offset)
            context.fail("buffer view [" + std::to_string(offset) + ", +" + std::to_string(length) +
                             ") lies outside buffers[" + std::to_string(buffer) + "] of " +
                             std::to_string(bufferLength) + " bytes",
                         where);
    }
    return views.size();
}

std::vector<std::string> checkImages(const Json& root, std::size_t bufferViewCount,
                                     const LoadContext& context) {
    const Json& images = arrayOrEmpty(root, "images", context);
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < images.size(); ++i) {
        const std::string where = at("images", i);
        if (!images[i].is_object()) context.fail("not an object", where);
        checkUri(images[i], where, context);
        std::string label;
        if (const auto name = images[i].find("name"); name != images[i].end() && name->is_string())
            label = name->get<std::string>();
        else if (const auto uri = images[i].find("uri");
                 uri != images[i].end() && !isDataUri(uri->get<std::string>()))
            label = uri->get<std::string>();
        labels.push_back(std::move(label));
        if (images[i].contains("bufferView")) {
            const auto view = unsignedMember(images[i], "bufferView", 0, context, where);
            if (view >= bufferViewCount)
                context.fail("bufferView index " + std::to_string(view) + " out of range",
                             where + ".bufferView");
        }
    }
    return labels;
}

void checkPrimitiveIndices(const Json& root, const LoadContext& context) {
    const std::size_t accessorCount = arrayOrEmpty(root, "accessors", context).size();
    const Json& meshes = arrayOrEmpty(root, "meshes", context);
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        if (!meshes[m].is_object()) context.fail("not an object", at("meshes", m));
        const auto primitives = meshes[m].find("primitives");
        if (primitives == meshes[m].end() || !primitives->is_array()) continue;
        for (std::size_t p = 0; p < primitives->size(); ++p) {
            const std::string where = at("meshes", m) + "." + at("primitives", p);
            const Json& primitive = (*primitives)[p];
            if (!primitive.is_object()) context.fail("not an object", where);
            const auto accessor = unsignedMember(primitive, "indices", 0, context, where);
            if (primitive.contains("indices") && accessor >= accessorCount)
                context.fail("accessor index " + std::to_string(accessor) + " out of range (" +
                                 std::to_string(accessorCount) + " accessors)",
                             where + ".indices");
        }
    }
}

// DocumentSummary::basisuOnlyImages.
std::vector<bool> basisuOnlyImages(const Json& root, std::size_t imageCount) {
    std::vector<bool> direct(imageCount, false), basisu(imageCount, false);
    const auto textures = root.find("textures");
    if (textures == root.end() || !textures->is_array()) return std::vector<bool>(imageCount, false);
    auto mark = [&](const Json& object, std::vector<bool>& marks) {
        const auto source = object.find("source");
        if (source != object.end() && source->is_number_unsigned() &&
            source->get<std::uint64_t>() < imageCount)
            marks[source->get<std::size_t>()] = true;
    };
    for (const Json& texture : *textures) {
        if (!texture.is_object()) continue;
        mark(texture, direct);
        const auto extensions = texture.find("extensions");
        if (extensions == texture.end() || !extensions->is_object()) continue;
        const auto extension = extensions->find("KHR_texture_basisu");
        if (extension != extensions->end() && extension->is_object()) mark(*extension, basisu);
    }
    std::vector<bool> only(imageCount, false);
    for (std::size_t i = 0; i < imageCount; ++i) only[i] = basisu[i] && !direct[i];
    return only;
}

} // namespace

bool isSupportedExtension(std::string_view name) {
    for (const auto supported : kSupportedExtensions)
        if (supported == name) return true;
    return false;
}

DocumentSummary precheckDocument(std::string_view jsonText, LoadContext& context) {
    Json root;
    try {
        root = Json::parse(jsonText.begin(), jsonText.end());
    } catch (const Json::parse_error& error) {
        context.fail(std::string("malformed JSON: ") + error.what(), "byte " + std::to_string(error.byte));
    } catch (const Json::exception& error) { // a number out of double's range (out_of_range.406)
        context.fail(std::string("malformed JSON: ") + error.what());
    }
    if (!root.is_object()) context.fail("the JSON document is not an object", "root");
    try {
        const auto asset = root.find("asset");
        if (asset == root.end() || !asset->is_object()) context.fail("no 'asset' object", "asset");
        const auto version = asset->find("version");
        if (version == asset->end() || !version->is_string())
            context.fail("no asset.version", "asset.version");
        const auto versionText = version->get<std::string>();
        if (!versionText.starts_with("2."))
            context.fail("glTF version " + versionText + " is not supported (2.x only)", "asset.version");

        checkExtensions(root, context);
        const auto bufferLengths = checkBuffers(root, context);
        const auto bufferViewCount = checkBufferViews(root, bufferLengths, context);
        DocumentSummary summary;
        summary.imageLabels = checkImages(root, bufferViewCount, context);
        summary.basisuOnlyImages = basisuOnlyImages(root, summary.imageLabels.size());
        const Json& buffers = arrayOrEmpty(root, "buffers", context);
        for (std::size_t i = 0; i < buffers.size(); ++i) {
            const Json* meshopt = nullptr;
            if (const auto ext = buffers[i].find("extensions"); ext != buffers[i].end() && ext->is_object())
                if (const auto m = ext->find("EXT_meshopt_compression"); m != ext->end() && m->is_object())
                    meshopt = &*m;
            const bool fallback = meshopt && meshopt->value("fallback", false) && !buffers[i].contains("uri");
            // Saturating: lengths near 2^64 must not wrap the sum below the limit.
            if (!fallback)
                summary.dataBufferBytes = bufferLengths[i] > ~std::uint64_t{0} - summary.dataBufferBytes
                                              ? ~std::uint64_t{0}
                                              : summary.dataBufferBytes + bufferLengths[i];
        }
        checkPrimitiveIndices(root, context);
        return summary;
    } catch (const Json::exception& error) {
        // A member of an unexpected JSON type: still the file's fault, still a LoadError.
        context.fail(std::string("unexpected JSON value: ") + error.what(), "JSON");
    }
}

} // namespace nacre::scene::gltf
