#include "gl/Context.h"

#include "gl/GL.h"

#include <sstream>

namespace nacre::gl {

const char* backendName(Backend backend) {
    switch (backend) {
    case Backend::Auto:
        return "auto";
    case Backend::Egl:
        return "egl";
    case Backend::Osmesa:
        return "osmesa";
    }
    return "?";
}

Backend parseBackend(const std::string& name) {
    if (name == "egl") return Backend::Egl;
    if (name == "osmesa") return Backend::Osmesa;
    if (name == "auto") return Backend::Auto;
    throw std::invalid_argument("unknown backend '" + name + "' (expected egl, osmesa or auto)");
}

std::string HeadlessContext::renderer() const {
    const auto* text = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return text ? text : "";
}

std::string HeadlessContext::version() const {
    const auto* text = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return text ? text : "";
}

namespace detail {
void loadGlFunctions(void* (*getProcAddress)(const char*), const char* who) {
    // glad wants GLADapiproc (*)(const char*); every loader's getProcAddress has that shape.
    int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(getProcAddress));
    if (version == 0) throw ContextError(std::string(who) + ": the GL functions could not be loaded");
    if (GLAD_VERSION_MAJOR(version) < 4 ||
        (GLAD_VERSION_MAJOR(version) == 4 && GLAD_VERSION_MINOR(version) < 5)) {
        std::ostringstream message;
        message << who << ": got OpenGL " << GLAD_VERSION_MAJOR(version) << "." << GLAD_VERSION_MINOR(version)
                << ", Nacre needs 4.5 core";
        throw ContextError(message.str());
    }
}
} // namespace detail

std::unique_ptr<HeadlessContext> createHeadlessContext(const ContextOptions& options) {
    std::vector<std::string> attempts;
    if (options.backend == Backend::Egl || options.backend == Backend::Auto) {
        if (auto context = detail::createEglContext(options.debug, attempts)) return context;
    }
    if (options.backend == Backend::Osmesa || options.backend == Backend::Auto) {
        if (auto context = detail::createOsmesaContext(options.debug, attempts)) return context;
    }
    std::ostringstream message;
    message << "no OpenGL 4.5 core context could be made (backend " << backendName(options.backend) << "):";
    for (const auto& attempt : attempts) message << "\n  - " << attempt;
    throw ContextError(message.str());
}

} // namespace nacre::gl
