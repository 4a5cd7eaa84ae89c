#include "render/LightUploadPass.h"

#include "render/Bindings.h"

#include <stdexcept>
#include <string>

namespace nacre::render {

void LightUploadPass::run(const FrameContext& frame) {
    LightTexels& texels = frame.resources.lights;
    const std::vector<GpuLight>& upload = frame.uploadedLights();
    // With tiled culling, the padding light after the frame's (paddingLight, LightData.h), written on its
    // own so the frame's lights are not copied to append it.
    const bool padding = frame.plan.has(PassKind::LightCull);
    const std::size_t count = upload.size() + (padding ? 1 : 0);
    // The shaders index the lights as texels of a buffer texture, which GL bounds (at least 65536 texels:
    // 13107 lights; llvmpipe allows 2^27).
    const GLint maxTexels = frame.resources.maxLightTexels;
    if (count * static_cast<std::size_t>(shading::LIGHT_TEXELS_PER_LIGHT) >
        static_cast<std::size_t>(maxTexels))
        throw std::runtime_error(
            std::to_string(upload.size()) + " lights: more than this GL's buffer textures hold (" +
            std::to_string(maxTexels / shading::LIGHT_TEXELS_PER_LIGHT - 1) + " lights)");
    if (!texels.buffer || texels.buffer.size() < count * sizeof(GpuLight)) {
        texels.buffer = gl::Buffer::create(std::max<std::size_t>(count, 1) * sizeof(GpuLight), nullptr,
                                           GL_DYNAMIC_STORAGE_BIT);
        texels.texels =
            gl::Texture::createBuffer(GL_RGBA32UI, texels.buffer.name()); // light_loop.glsl's lightAt
    }
    if (!upload.empty())
        glNamedBufferSubData(texels.buffer.name(), 0,
                             static_cast<GLsizeiptr>(upload.size() * sizeof(GpuLight)), upload.data());
    if (padding) {
        const GpuLight light = paddingLight();
        glNamedBufferSubData(texels.buffer.name(), static_cast<GLintptr>(upload.size() * sizeof(GpuLight)),
                             sizeof(GpuLight), &light);
    }
    glBindTextureUnit(unit(shading::LIGHT_TEXELS_UNIT), texels.texels.name());
    frame.stats.lightsTotal = frame.lights.all.size();
    frame.stats.lightsShaded = frame.lights.all.size();
    // Every light is evaluated at every covered pixel unless the cull pass says otherwise.
    frame.stats.lightsPerPixelMean = static_cast<double>(upload.size());
    frame.stats.lightsPerPixelMax = upload.size();
}

} // namespace nacre::render
