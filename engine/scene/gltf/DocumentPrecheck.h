#pragma once
// Checks on the raw JSON, run before tinygltf parses it: tinygltf opens external files and reads
// image bytes out of buffer views while it parses, so whatever it would trust must be checked first.
//   - the JSON is well formed, an object, with asset.version 2.x (glTF 2.0 §3.2 "Asset");
//   - extensionsRequired only names supported extensions (§3.12); unsupported used ones: warnings;
//   - every buffer and image uri is data: or confined to the model's folder (§2.8 "URIs");
//   - every buffer view lies inside its buffer's declared byteLength (§3.6.1), 64-bit arithmetic;
//   - image.bufferView and primitive.indices name existing elements (tinygltf indexes them blindly).

#include "LoadContext.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace nacre::scene::gltf {

bool isSupportedExtension(std::string_view name);

struct DocumentSummary {
    std::vector<std::string> imageLabels; // name, else external uri, else "": for messages
    // Per image: referenced only as a texture's KHR_texture_basisu source, never as a texture's own
    // source. Nacre cannot decode KTX2 (Debian 12 has no library for it), and needs not: such a texture
    // falls back to its PNG or JPEG source, so the image is left undecoded.
    std::vector<bool> basisuOnlyImages;
    // The byteLength sum of the buffers that hold data (LoadLimits::maxBufferBytes):
    // EXT_meshopt_compression's fallback buffers are left out, since the meshopt decoder bounds what it
    // writes into them itself.
    std::uint64_t dataBufferBytes = 0;
};

DocumentSummary precheckDocument(std::string_view jsonText, LoadContext& context);

} // namespace nacre::scene::gltf
