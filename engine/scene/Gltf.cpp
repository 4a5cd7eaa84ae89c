#include "scene/Gltf.h"

#include "gltf/AccessorReader.h"
#include "gltf/AnimationConverter.h"
#include "gltf/DocumentPrecheck.h"
#include "gltf/DracoDecoder.h"
#include "gltf/GlbContainer.h"
#include "gltf/ImageDecoder.h"
#include "gltf/InstancingConverter.h"
#include "gltf/LoadContext.h"
#include "gltf/MaterialConverter.h"
#include "gltf/MeshConverter.h"
#include "gltf/MeshoptDecoder.h"
#include "gltf/NodeConverter.h"
#include "gltf/SkinConverter.h"
#include "gltf/UriConfinement.h"
#include "scene/SpecularGlossiness.h"

#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <span>
#include <sstream>
#include <tiny_gltf.h>

namespace nacre::scene {
namespace {

using gltf::LoadContext;

std::vector<std::uint8_t> readWholeFile(const std::filesystem::path& file, const LoadContext& context) {
    std::error_code error;
    if (!std::filesystem::exists(file, error)) context.fail("file not found", "file");
    if (!std::filesystem::is_regular_file(file, error)) context.fail("not a regular file", "file");
    std::ifstream stream(file, std::ios::binary);
    if (!stream) context.fail(std::string("cannot open the file: ") + std::strerror(errno), "file");
    const auto size = std::filesystem::file_size(file, error);
    if (error) context.fail("cannot read the file size: " + error.message(), "file");
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    stream.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!stream) context.fail("read error", "file");
    if (bytes.empty()) context.fail("the file is empty", "file");
    // tinygltf takes unsigned int lengths.
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        context.fail("file larger than 4 GiB", "file");
    return bytes;
}

std::string firstLines(const std::string& text) {
    std::string trimmed = text;
    while (!trimmed.empty() && (trimmed.back() == '\n' || trimmed.back() == ' ')) trimmed.pop_back();
    for (char& c : trimmed)
        if (c == '\n') c = ';';
    return trimmed;
}

// Everything tinygltf parsed, converted to the scene model. Conversion order follows the references:
// images <- textures <- materials <- meshes <- nodes <- scenes.
Scene convertModel(tinygltf::Model& model, const std::vector<bool>& undecodedImages, const LoadLimits& limits,
                   LoadContext& context) {
    Scene scene;
    scene.images = gltf::convertImages(model, undecodedImages, context);
    scene.samplers = gltf::convertSamplers(model, context);
    scene.textures = gltf::convertTextures(model, context);
    scene.materials = gltf::convertMaterials(model, scene.textures, context);
    if (const auto variants = model.extensions.find("KHR_materials_variants");
        variants != model.extensions.end()) {
        const tinygltf::Value& list = variants->second.Get("variants");
        if (!list.IsArray()) context.fail("'variants' is not an array", "extensions.KHR_materials_variants");
        for (std::size_t v = 0; v < list.ArrayLen(); ++v) {
            const tinygltf::Value& name = list.Get(static_cast<int>(v)).Get("name");
            if (!name.IsString())
                context.fail("a variant needs a name",
                             "extensions.KHR_materials_variants.variants[" + std::to_string(v) + "]");
            scene.materialVariants.push_back(name.Get<std::string>());
        }
    }
    // KHR_materials_pbrSpecularGlossiness: converted to metallic-roughness here (SpecularGlossiness.h).
    std::vector<std::string> conversionWarnings;
    convertSpecularGlossiness(scene, conversionWarnings);
    for (const std::string& warning : conversionWarnings) context.warn(warning, "materials");
    // Compressed data first: views decoded in place, primitives into plain accessors, read below like
    // any other.
    gltf::decodeMeshoptViews(model, context);
    gltf::decodeDracoPrimitives(model, context);
    const gltf::AccessorReader reader(model, context, limits.maxAccessorBytes);
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        scene.meshes.push_back(gltf::convertMesh(model, m, reader, context));
    scene.cameras = gltf::convertCameras(model, context);
    scene.lights = gltf::convertLights(model, context);
    scene.nodes = gltf::convertNodes(model, limits.maxNodeDepth, context);
    gltf::convertScenes(model, scene, context);
    gltf::convertInstancing(model, scene.nodes, reader, context);
    scene.skins = gltf::convertSkins(model, reader, context);
    gltf::checkSkinnedMeshes(scene, context);
    scene.animations = gltf::convertAnimations(model, scene, reader, context);
    return scene;
}

} // namespace

Scene loadGltf(const std::filesystem::path& file, const LoadOptions& options) {
    LoadContext context(file.string());
    const std::vector<std::uint8_t> bytes = readWholeFile(file, context);

    // The magic decides, the extension only insists: a ".glb" that is not GLB is an error.
    const bool isGlb = gltf::startsWithGlbMagic(bytes) || file.extension() == ".glb";
    std::string_view json;
    gltf::GlbChunks glbChunks;
    if (isGlb) {
        glbChunks = gltf::parseGlbContainer(bytes, context);
        json = glbChunks.json;
    } else {
        json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }
    const gltf::DocumentSummary summary = gltf::precheckDocument(json, context);

    gltf::ConfinedFileSystem fileSystem(file.parent_path().empty() ? std::filesystem::path(".")
                                                                   : file.parent_path());
    // LoadLimits, before tinygltf allocates what the JSON claims.
    const std::uint64_t bufferBytes = summary.dataBufferBytes;
    if (bufferBytes > options.limits.maxBufferBytes)
        context.fail("the buffers declare " + std::to_string(bufferBytes) + " bytes, over the limit of " +
                         std::to_string(options.limits.maxBufferBytes) +
                         " (nacre-shot --max-buffer-bytes N raises it)",
                     "buffers");
    gltf::ImageDecodeLog imageLog;
    imageLog.leaveUndecoded = summary.basisuOnlyImages;
    imageLog.maxImagePixels = options.limits.maxImagePixels;
    imageLog.maxTotalPixels = options.limits.maxTotalImagePixels;
    tinygltf::TinyGLTF parser;
    parser.SetFsCallbacks(fileSystem.callbacks());
    parser.SetImageLoader(&gltf::decodeImageForTinygltf, &imageLog);

    // tinygltf 2.7's objections to Draco and meshopt files, answered in a copy of the JSON
    // (DracoDecoder.h, MeshoptDecoder.h).
    std::optional<std::string> patchedJson = gltf::dracoIndexViewsForTinygltf(json);
    if (auto meshopt = gltf::meshoptFallbacksForTinygltf(patchedJson ? std::string_view(*patchedJson) : json))
        patchedJson = std::move(meshopt);
    std::vector<std::uint8_t> patchedGlb;
    std::span<const std::uint8_t> glbBytes(bytes);
    if (patchedJson) {
        json = *patchedJson;
        if (isGlb) {
            patchedGlb = gltf::buildGlb(json, glbChunks.bin);
            glbBytes = patchedGlb;
        }
    }

    tinygltf::Model model;
    std::string error;
    std::string warning;
    const bool parsed =
        isGlb ? parser.LoadBinaryFromMemory(&model, &error, &warning, glbBytes.data(),
                                            static_cast<unsigned>(glbBytes.size()),
                                            fileSystem.rootForTinygltf())
              : parser.LoadASCIIFromString(&model, &error, &warning, json.data(),
                                           static_cast<unsigned>(json.size()), fileSystem.rootForTinygltf());
    // The specific causes first: they explain tinygltf's generic failure.
    if (!fileSystem.violations().empty())
        context.fail("refused to read outside the model's folder: " + fileSystem.violations().front(), "uri");
    if (imageLog.failedIndex) {
        const auto index = static_cast<std::size_t>(*imageLog.failedIndex);
        const std::string label =
            index < summary.imageLabels.size() ? summary.imageLabels[index] : std::string();
        context.fail("cannot decode image" + (label.empty() ? std::string() : " \"" + label + "\"") + ": " +
                         imageLog.failure,
                     gltf::at("images", index));
    }
    if (!parsed) context.fail("invalid glTF: " + firstLines(error), "tinygltf");

    Scene scene = convertModel(model, summary.basisuOnlyImages, options.limits, context);
    scene.sourcePath = file.string();
    scene.warnings = context.takeWarnings();
    return scene;
}

} // namespace nacre::scene
