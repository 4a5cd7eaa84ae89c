#include "render/MetallicRoughnessInAlpha.h"

#include <stdexcept>
#include <string>

namespace nacre::render {
namespace {

const scene::Texture* textureOf(const scene::Scene& scene, const scene::TextureRef& ref) {
    if (!ref.present() || static_cast<std::size_t>(ref.texture) >= scene.textures.size()) return nullptr;
    const scene::Texture& texture = scene.textures[static_cast<std::size_t>(ref.texture)];
    if (texture.image < 0 || static_cast<std::size_t>(texture.image) >= scene.images.size()) return nullptr;
    return &texture;
}

} // namespace

bool canCarryMetallicRoughnessInAlpha(const scene::Scene& scene, const scene::Material& material) {
    if (material.alphaMode != scene::AlphaMode::Opaque) return false;
    const scene::TextureRef* refs[] = {&material.baseColorTexture, &material.metallicRoughnessTexture,
                                       &material.normalTexture};
    const scene::Texture* first = textureOf(scene, *refs[0]);
    if (!first) return false;
    const scene::Image& firstImage = scene.images[static_cast<std::size_t>(first->image)];
    for (const scene::TextureRef* ref : refs) {
        const scene::Texture* texture = textureOf(scene, *ref);
        if (!texture) return false;
        const scene::Image& image = scene.images[static_cast<std::size_t>(texture->image)];
        if (image.width != firstImage.width || image.height != firstImage.height) return false;
        if (texture->sampler != first->sampler) return false;
        if (!ref->mapsLike(*refs[0])) return false;
    }
    return true;
}

std::vector<std::uint8_t> withAlphaFrom(const scene::Image& color, const scene::Image& source, int channel) {
    if (color.width != source.width || color.height != source.height)
        throw std::invalid_argument("withAlphaFrom: " + color.name + " and " + source.name +
                                    " differ in size");
    if (channel < 0 || channel > 3)
        throw std::invalid_argument("withAlphaFrom: channel " + std::to_string(channel));
    const std::size_t bytes =
        static_cast<std::size_t>(color.width) * static_cast<std::size_t>(color.height) * 4;
    if (color.rgba.size() != bytes || source.rgba.size() != bytes)
        throw std::invalid_argument("withAlphaFrom: " + color.name + " or " + source.name +
                                    " has no RGBA8 pixels");
    std::vector<std::uint8_t> packed(color.rgba);
    for (std::size_t i = 0; i < bytes; i += 4)
        packed[i + 3] = source.rgba[i + static_cast<std::size_t>(channel)];
    return packed;
}

} // namespace nacre::render
