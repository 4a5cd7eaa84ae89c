#include "image/AtomicFile.h"
#include "image/ExrHeaderCheck.h"
#include "image/Image.h"

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace nacre::image {

namespace {

namespace oiio = OIIO;

std::string describe(const std::string& detail) {
    return detail.empty() ? "unknown OpenImageIO error" : detail;
}

std::size_t valueCount(int width, int height, int channels) {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
           static_cast<std::size_t>(channels);
}

// Writes `data` (interleaved, `pixelType`) to `path` through a temporary file in the same folder.
void writeAtomically(const std::filesystem::path& path, const oiio::ImageSpec& spec, oiio::TypeDesc pixelType,
                     const void* data) {
    // The format comes from the target's name; the bytes go to the temporary.
    std::unique_ptr<oiio::ImageOutput> output = oiio::ImageOutput::create(path.string());
    if (!output) {
        throw ImageError("cannot write " + path.string() + ": " + describe(oiio::geterror()));
    }
    detail::AtomicFile file(path);
    if (!output->open(file.temporaryPath().string(), spec)) {
        throw ImageError("cannot write " + path.string() + ": " + describe(output->geterror()));
    }
    if (!output->write_image(pixelType, data)) {
        const std::string error = output->geterror();
        output->close();
        throw ImageError("cannot write " + path.string() + ": " + describe(error));
    }
    // close() flushes: only a closed, complete file may be renamed over the target.
    if (!output->close()) {
        throw ImageError("cannot write " + path.string() + ": " + describe(output->geterror()));
    }
    output.reset();
    file.commit();
}

void readPixels(oiio::ImageInput& input, const std::filesystem::path& path, int channels, oiio::TypeDesc type,
                void* data) {
    if (!input.read_image(0, 0, 0, channels, type, data)) {
        throw ImageError("cannot read " + path.string() + ": " + describe(input.geterror()));
    }
}

// Integer pixels as value / max of the type, with no transfer function.
template <typename Stored>
std::vector<float> readNormalized(oiio::ImageInput& input, const std::filesystem::path& path, int channels,
                                  std::size_t count) {
    std::vector<Stored> stored(count);
    readPixels(input, path, channels, oiio::BaseTypeFromC<Stored>::value, stored.data());
    constexpr float maxValue = static_cast<float>(std::numeric_limits<Stored>::max());
    std::vector<float> values(count);
    std::transform(stored.begin(), stored.end(), values.begin(),
                   [](Stored value) { return static_cast<float>(value) / maxValue; });
    return values;
}

void requireShape(const std::filesystem::path& path, int width, int height, int channels, int minChannels,
                  int maxChannels) {
    if (width <= 0 || height <= 0) {
        throw ImageError("cannot write " + path.string() + ": empty image " + std::to_string(width) + "x" +
                         std::to_string(height));
    }
    if (channels < minChannels || channels > maxChannels) {
        throw ImageError("cannot write " + path.string() + ": " + std::to_string(channels) +
                         " channels, expected " + std::to_string(minChannels) + " to " +
                         std::to_string(maxChannels));
    }
}

// OpenEXR allocates what its headers declare before reading it: they are walked first.
void checkExrHeaders(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::uint8_t magic[4] = {};
    if (!in.read(reinterpret_cast<char*>(magic), 4) || !startsWithExrMagic(magic)) return;
    in.seekg(0);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    if (const auto problem = exrHeaderProblem(bytes))
        throw ImageError("cannot read " + path.string() + ": malformed OpenEXR headers: " + *problem);
}

} // namespace

ImageF readImage(const std::filesystem::path& path, std::uint64_t maxPixels) {
    checkExrHeaders(path);
    oiio::ImageSpec config;
    // Keep PNG/TIFF alpha as stored: by default OIIO premultiplies it on read, which would change RGB.
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<oiio::ImageInput> input = oiio::ImageInput::open(path.string(), &config);
    if (!input) {
        throw ImageError("cannot read " + path.string() + ": " + describe(oiio::geterror()));
    }
    const oiio::ImageSpec& spec = input->spec();
    ImageF image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0) {
        throw ImageError("cannot read " + path.string() + ": empty image");
    }
    const std::uint64_t pixels = std::uint64_t(image.width) * std::uint64_t(image.height);
    if (pixels > maxPixels) {
        throw ImageError("cannot read " + path.string() + ": " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " pixels, over the limit of " +
                         std::to_string(maxPixels) + " (--max-image-pixels raises it)");
    }
    const std::size_t count = valueCount(image.width, image.height, image.channels);
    // 8- and 16-bit files are read as stored and divided here: OIIO's own conversion multiplies by
    // 1/255, which is one ulp away from value / 255 for some values.
    if (spec.format == oiio::TypeDesc::UINT8) {
        image.pixels = readNormalized<std::uint8_t>(*input, path, image.channels, count);
    } else if (spec.format == oiio::TypeDesc::UINT16) {
        image.pixels = readNormalized<std::uint16_t>(*input, path, image.channels, count);
    } else {
        image.pixels.resize(count);
        readPixels(*input, path, image.channels, oiio::TypeDesc::FLOAT, image.pixels.data());
    }
    input->close();
    return image;
}

void writePng8(const std::filesystem::path& path, int width, int height, int channels,
               const std::uint8_t* data) {
    requireShape(path, width, height, channels, 1, 4);
    if (data == nullptr) throw ImageError("cannot write " + path.string() + ": no pixel data");
    oiio::ImageSpec spec(width, height, channels, oiio::TypeDesc::UINT8);
    // The bytes are final values: OIIO must not un-premultiply them on the way out.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    writeAtomically(path, spec, oiio::TypeDesc::UINT8, data);
}

void writeExrFloat(const std::filesystem::path& path, const ImageF& image) {
    requireShape(path, image.width, image.height, image.channels, 3, 4);
    if (image.pixels.size() != valueCount(image.width, image.height, image.channels)) {
        throw ImageError("cannot write " + path.string() + ": pixel buffer holds " +
                         std::to_string(image.pixels.size()) + " values, expected " +
                         std::to_string(valueCount(image.width, image.height, image.channels)));
    }
    oiio::ImageSpec spec(image.width, image.height, image.channels, oiio::TypeDesc::FLOAT);
    // Lossless, so that a written AOV reads back bit for bit.
    spec.attribute("compression", "zip");
    writeAtomically(path, spec, oiio::TypeDesc::FLOAT, image.pixels.data());
}

std::vector<std::uint8_t> quantizeToUint8(const ImageF& image) {
    std::vector<std::uint8_t> bytes(image.pixels.size());
    std::transform(image.pixels.begin(), image.pixels.end(), bytes.begin(), [](float value) {
        // NaN fails both comparisons of clamp's contract, so map it to 0 explicitly.
        const float clamped = std::isnan(value) ? 0.0f : std::clamp(value, 0.0f, 1.0f);
        return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
    });
    return bytes;
}

} // namespace nacre::image
