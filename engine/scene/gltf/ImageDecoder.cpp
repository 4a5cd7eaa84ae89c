#include "ImageDecoder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <stdexcept>

namespace nacre::scene::gltf {
namespace {

// OIIO picks its reader from the file name's extension, so name the memory buffer after its signature.
std::string formatNameFor(std::span<const std::uint8_t> encoded) {
    static constexpr std::uint8_t kPng[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (encoded.size() >= 8 && std::equal(std::begin(kPng), std::end(kPng), encoded.begin()))
        return "memory.png";
    if (encoded.size() >= 3 && encoded[0] == 0xFF && encoded[1] == 0xD8 && encoded[2] == 0xFF)
        return "memory.jpg";
    // KTX2 (KHR_texture_basisu): Debian 12 ships no KTX2 or Basis Universal library to transcode it.
    static constexpr std::uint8_t kKtx2[] = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB};
    if (encoded.size() >= 12 && std::equal(std::begin(kKtx2), std::end(kKtx2), encoded.begin()))
        throw std::runtime_error(
            "KTX2 data (KHR_texture_basisu), which Nacre cannot decode: Debian 12 has no "
            "KTX2 or Basis Universal library");
    throw std::runtime_error("neither PNG nor JPEG data (glTF 2.0 allows only these two)");
}

} // namespace

DecodedImage decodeImage(std::span<const std::uint8_t> encoded, std::uint64_t maxPixels) {
    const std::string name = formatNameFor(encoded);
    OIIO::Filesystem::IOMemReader reader(encoded.data(), encoded.size());
    OIIO::ImageSpec config;
    // glTF colors are straight (unassociated) alpha; OIIO would premultiply PNGs otherwise.
    config.attribute("oiio:UnassociatedAlpha", 1);
    // The readers find their proxy in the config ("oiio:ioproxy", a pointer), not only in open()'s argument.
    OIIO::Filesystem::IOProxy* proxy = &reader;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    auto input = OIIO::ImageInput::open(name, &config, proxy);
    if (!input) throw std::runtime_error(OIIO::geterror());

    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1)
        throw std::runtime_error("invalid image size " + std::to_string(spec.width) + "x" +
                                 std::to_string(spec.height));
    // Refused from the header, before the pixels are allocated (a decompression bomb is a few KB).
    const std::uint64_t pixels = std::uint64_t(spec.width) * std::uint64_t(spec.height);
    if (pixels > std::min(maxPixels, kMaxImagePixels))
        throw std::runtime_error("the image's " + std::to_string(spec.width) + "x" +
                                 std::to_string(spec.height) + " pixels are over the limit of " +
                                 std::to_string(std::min(maxPixels, kMaxImagePixels)) +
                                 " pixels a texture (nacre-shot --max-image-pixels N raises it)");
    const int channels = spec.nchannels;
    if (channels < 1 || channels > 4)
        throw std::runtime_error("unsupported channel count " + std::to_string(channels));

    const auto pixelCount = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
    std::vector<std::uint8_t> stored(pixelCount * static_cast<std::size_t>(channels));
    // Conversion to UINT8 rounds 16-bit sources, as Scene.h documents.
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, stored.data()))
        throw std::runtime_error(input->geterror());
    input->close();

    DecodedImage image;
    image.width = spec.width;
    image.height = spec.height;
    image.rgba.resize(pixelCount * 4);
    for (std::size_t pixel = 0; pixel < pixelCount; ++pixel) {
        const std::uint8_t* source = &stored[pixel * static_cast<std::size_t>(channels)];
        std::uint8_t* target = &image.rgba[pixel * 4];
        switch (channels) {
        case 1: // gray
            target[0] = target[1] = target[2] = source[0];
            target[3] = 255;
            break;
        case 2: // gray + alpha
            target[0] = target[1] = target[2] = source[0];
            target[3] = source[1];
            break;
        case 3:
            target[0] = source[0], target[1] = source[1], target[2] = source[2];
            target[3] = 255;
            break;
        default:
            target[0] = source[0], target[1] = source[1], target[2] = source[2], target[3] = source[3];
            break;
        }
    }
    return image;
}

bool decodeImageForTinygltf(tinygltf::Image* image, int imageIndex, std::string* err, std::string* /*warn*/,
                            int /*requestedWidth*/, int /*requestedHeight*/, const unsigned char* bytes,
                            int size, void* userData) {
    auto* log = static_cast<ImageDecodeLog*>(userData);
    if (log && imageIndex >= 0 && static_cast<std::size_t>(imageIndex) < log->leaveUndecoded.size() &&
        log->leaveUndecoded[static_cast<std::size_t>(imageIndex)])
        return true; // left empty: only a KHR_texture_basisu source, which no texture samples
    try {
        if (bytes == nullptr || size <= 0) throw std::runtime_error("no image data");
        const std::uint64_t maxPixels = log ? log->maxImagePixels : kMaxImagePixels;
        DecodedImage decoded = decodeImage({bytes, static_cast<std::size_t>(size)}, maxPixels);
        if (log) {
            log->totalPixels += std::uint64_t(decoded.width) * std::uint64_t(decoded.height);
            if (log->totalPixels > log->maxTotalPixels)
                throw std::runtime_error("the images so far hold " + std::to_string(log->totalPixels) +
                                         " pixels, over the limit of " + std::to_string(log->maxTotalPixels) +
                                         " in all (nacre-shot --max-total-image-pixels N raises it)");
        }
        image->width = decoded.width;
        image->height = decoded.height;
        image->component = 4;
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        image->image = std::move(decoded.rgba);
        return true;
    } catch (const std::exception& error) {
        // Exceptions must not cross tinygltf's C-style callback boundary: report through the log.
        if (log && !log->failedIndex) {
            log->failedIndex = imageIndex;
            log->failure = error.what();
        }
        if (err) *err += "image " + std::to_string(imageIndex) + ": " + error.what() + "\n";
        return false;
    }
}

} // namespace nacre::scene::gltf
