#include "render/MotionUploadPass.h"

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

} // namespace

void appendMotion(const Drawable& drawable, const glm::dvec3& eye, std::vector<glm::mat4>& matrices,
                  std::vector<glm::vec2>& morph, DrawMotion& placed) {
    placed.skinBase = static_cast<int>(matrices.size());
    for (const glm::dmat4& skin : drawable.skinMatrices) {
        glm::dmat4 relative = skin;
        relative[3] = glm::dvec4(glm::dvec3(skin[3]) - eye, 1.0);
        matrices.push_back(glm::mat4(relative));
    }
    placed.morphBase = static_cast<int>(morph.size());
    for (std::size_t t = 0; t < drawable.morphWeights.size(); ++t) {
        const double weight = drawable.morphWeights[t];
        if (weight != 0.0) morph.emplace_back(static_cast<float>(t), static_cast<float>(weight));
    }
    placed.morphCount = static_cast<int>(morph.size()) - placed.morphBase;
}

void MotionUploadPass::run(const FrameContext& frame) {
    FrameMotion& motion = frame.resources.motion;
    motion.draws.assign(frame.visible.size(), DrawMotion{});
    std::vector<glm::mat4> matrices;
    std::vector<glm::vec2> morph;
    for (std::size_t i = 0; i < frame.visible.size(); ++i)
        if (frame.visible[i]->moves())
            appendMotion(*frame.visible[i], frame.view.eye, matrices, morph, motion.draws[i]);
    upload(motion.skinMatrices, matrices);
    upload(motion.morphWeights, morph);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, unit(shading::SKIN_MATRICES_BINDING),
                     motion.skinMatrices.name());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, unit(shading::MORPH_WEIGHTS_BINDING),
                     motion.morphWeights.name());
}

} // namespace nacre::render
