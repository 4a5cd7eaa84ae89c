#include "render/DrawUploadPass.h"

#include "render/Bindings.h"

namespace nacre::render {
namespace {

// Grows `buffer` to hold `bytes` (doubling, so that a frame with a little more motion does not
// reallocate) and writes `values` at its start.
template <typename T> void upload(gl::Buffer& buffer, const std::vector<T>& values) {
    const std::size_t bytes = std::max<std::size_t>(values.size(), 1) * sizeof(T);
    if (!buffer || buffer.size() < bytes)
        buffer = gl::Buffer::create(std::max(bytes, buffer ? 2 * buffer.size() : bytes), nullptr,
                                    GL_DYNAMIC_STORAGE_BIT);
    if (!values.empty())
        glNamedBufferSubData(buffer.name(), 0, static_cast<GLsizeiptr>(values.size() * sizeof(T)),
                             values.data());
}

// Pads `values` so that what is appended next starts at a multiple of `alignment` bytes (a draw binds
// its own range of a uniform block there).
template <typename T> void padToAlignment(std::vector<T>& values, int alignment, const T& padding) {
    while ((values.size() * sizeof(T)) % static_cast<std::size_t>(alignment) != 0) values.push_back(padding);
}

} // namespace

void appendMotion(const Drawable& drawable, const glm::dvec3& eye, int uniformAlignment,
                  std::vector<glm::mat4>& matrices, std::vector<glm::vec2>& morph, DrawSlot& placed) {
    if (!drawable.skinMatrices.empty()) padToAlignment(matrices, uniformAlignment, glm::mat4(1.0f));
    placed.skinBase = static_cast<int>(matrices.size());
    for (const glm::dmat4& skin : drawable.skinMatrices) matrices.push_back(cameraRelative(skin, eye));
    // The morph list too: its range starts aligned, and ends on a whole vec4 (two pairs).
    if (!drawable.morphWeights.empty()) padToAlignment(morph, uniformAlignment, glm::vec2(0.0f));
    placed.morphBase = static_cast<int>(morph.size());
    for (std::size_t t = 0; t < drawable.morphWeights.size(); ++t) {
        const double weight = drawable.morphWeights[t];
        if (weight != 0.0) morph.emplace_back(static_cast<float>(t), static_cast<float>(weight));
    }
    placed.morphCount = static_cast<int>(morph.size()) - placed.morphBase;
    // A bound range of at least one whole vec4 (two pairs), so that even an empty list can be bound.
    if (!drawable.morphWeights.empty())
        while (morph.size() - static_cast<std::size_t>(placed.morphBase) < 2 || morph.size() % 2 != 0)
            morph.emplace_back(0.0f);
}

std::size_t appendInstanceRun(std::span<const Drawable* const> visible, std::size_t first,
                              const glm::dvec3& eye, std::vector<glm::mat4>& matrices,
                              std::span<DrawSlot> slots) {
    const Drawable& lead = *visible[first];
    slots[first].instanceBase = static_cast<int>(matrices.size());
    std::size_t end = first;
    // One draw has one winding: a mirrored instance starts a run of its own.
    while (end < visible.size() && visible[end]->instanceGroup == lead.instanceGroup &&
           visible[end]->mesh == lead.mesh && visible[end]->primitive == lead.primitive &&
           visible[end]->mirrored == lead.mirrored) {
        matrices.push_back(cameraRelative(visible[end]->world, eye));
        slots[end].instanceCount = 0; // drawn by the run's first
        ++end;
    }
    slots[first].instanceCount = static_cast<int>(end - first);
    return end;
}

void DrawUploadPass::run(const FrameContext& frame) {
    FrameDrawData& data = frame.resources.drawData;
    data.draws.assign(frame.visible.size(), DrawSlot{});
    std::vector<glm::mat4> skinMatrices, instanceMatrices;
    std::vector<glm::vec2> morph;
    for (std::size_t i = 0; i < frame.visible.size();) {
        const Drawable& drawable = *frame.visible[i];
        if (drawable.moves())
            appendMotion(drawable, frame.view.eye, frame.resources.uniformOffsetAlignment, skinMatrices,
                         morph, data.draws[i]);
        i = drawable.instanceGroup >= 0
                ? appendInstanceRun(frame.visible, i, frame.view.eye, instanceMatrices, data.draws)
                : i + 1;
    }
    upload(data.skinMatrices, skinMatrices);
    upload(data.morphWeights, morph);
    upload(data.instanceMatrices, instanceMatrices);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, unit(shading::INSTANCE_MATRICES_BINDING),
                     data.instanceMatrices.name());
}

} // namespace nacre::render
