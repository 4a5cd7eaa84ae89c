// OSMesa: Mesa's off-screen renderer, the fallback where EGL is missing. Its core 4.5 context is
// asked for by attributes; GL functions are loaded through OSMesaGetProcAddress (libepoxy cannot).
// This file must not see glad's header: osmesa.h brings the system GL/gl.h.
#include "gl/Context.h"

#include <GL/osmesa.h>
#include <vector>

namespace nacre::gl::detail {
namespace {

class OsmesaContext final : public HeadlessContext {
  public:
    explicit OsmesaContext(OSMesaContext context) : context_(context) {}
    ~OsmesaContext() override { OSMesaDestroyContext(context_); }
    bool makeCurrent() {
        // OSMesa renders to client memory; Nacre draws into framebuffer objects, so the default
        // framebuffer only has to exist: 1x1 RGBA.
        return OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
    }
    std::string description() const override { return "OSMesa"; }

  private:
    OSMesaContext context_;
    std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
};

void* osmesaProc(const char* name) {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

} // namespace

std::unique_ptr<HeadlessContext> createOsmesaContext(bool /*debug: OSMesa has no debug flag*/,
                                                     std::vector<std::string>& attempts) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    OSMesaContext raw = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!raw) {
        attempts.push_back("OSMesa: OSMesaCreateContextAttribs(4.5 core) failed");
        return nullptr;
    }
    auto context = std::make_unique<OsmesaContext>(raw);
    if (!context->makeCurrent()) {
        attempts.push_back("OSMesa: OSMesaMakeCurrent failed");
        return nullptr;
    }
    loadGlFunctions(&osmesaProc, "OSMesa");
    return context;
}

} // namespace nacre::gl::detail
