#pragma once
// Headless OpenGL 4.5 core contexts: EGL (NVIDIA/AMD device platform, Mesa surfaceless) or OSMesa.
// Rendering goes to framebuffer objects; none of these contexts has a window surface.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace nacre::gl {

enum class Backend { Auto, Egl, Osmesa };
const char* backendName(Backend backend);
Backend parseBackend(const std::string& name); // "egl", "osmesa", "auto"; throws std::invalid_argument

// Thrown when no context could be made: says what was tried, and what each attempt answered.
class ContextError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ContextOptions {
    Backend backend = Backend::Auto;
    bool debug = true; // a KHR_debug context, so that DebugOutput gets every message
};

// A current GL context for the lifetime of the object, with GL functions loaded.
class HeadlessContext {
  public:
    virtual ~HeadlessContext() = default;
    HeadlessContext() = default;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    virtual std::string description() const = 0; // "EGL surfaceless (Mesa)", "OSMesa", ...
    std::string renderer() const;                // GL_RENDERER
    std::string version() const;                 // GL_VERSION
};

// Makes a context as asked. Backend::Auto tries EGL, then OSMesa. Throws ContextError listing
// every attempt and its error when none succeeds.
std::unique_ptr<HeadlessContext> createHeadlessContext(const ContextOptions& options = {});

// One attempt per backend (internal, shared by Context.cpp and the backends).
namespace detail {
std::unique_ptr<HeadlessContext> createEglContext(bool debug, std::vector<std::string>& attempts);
std::unique_ptr<HeadlessContext> createOsmesaContext(bool debug, std::vector<std::string>& attempts);
void loadGlFunctions(void* (*getProcAddress)(const char*), const char* who);
} // namespace detail

} // namespace nacre::gl
