// EGL without a window system. Order of attempts (first that gives a 4.5 core context wins):
//   1. the EGL device platform on a hardware device (what NVIDIA's and Mesa's GPU drivers offer),
//   2. Mesa's surfaceless platform (llvmpipe on a machine with no GPU and no display server),
//   3. the device platform on a software device.
// Plain eglGetDisplay(EGL_DEFAULT_DISPLAY) is not used: without a display server it fails unless
// EGL_PLATFORM=surfaceless is set in the environment.
#define EGL_NO_X11
#define MESA_EGL_NO_X11_HEADERS
#include "gl/Context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <cstring>
#include <sstream>

namespace nacre::gl::detail {
namespace {

std::string eglErrorName(EGLint error) {
    switch (error) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
        return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
        return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
        return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
        return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
        return "EGL_CONTEXT_LOST";
    default: {
        std::ostringstream text;
        text << "EGL error 0x" << std::hex << error;
        return text.str();
    }
    }
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t length = std::strlen(name);
    for (const char* at = std::strstr(list, name); at; at = std::strstr(at + 1, name)) {
        const bool startsWord = at == list || at[-1] == ' ';
        const bool endsWord = at[length] == ' ' || at[length] == '\0';
        if (startsWord && endsWord) return true;
    }
    return false;
}

class EglContext final : public HeadlessContext {
  public:
    EglContext(EGLDisplay display, EGLContext context, std::string description)
        : display_(display), context_(context), description_(std::move(description)) {}
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    std::string description() const override { return description_; }

  private:
    EGLDisplay display_;
    EGLContext context_;
    std::string description_;
};

// Initializes `display` and makes a current 4.5 core context on it, or says why not.
std::unique_ptr<HeadlessContext> tryDisplay(EGLDisplay display, const std::string& what, bool debug,
                                            std::vector<std::string>& attempts) {
    auto fail = [&](const std::string& step) -> std::unique_ptr<HeadlessContext> {
        attempts.push_back("EGL " + what + ": " + step + " failed (" + eglErrorName(eglGetError()) + ")");
        if (display != EGL_NO_DISPLAY) eglTerminate(display);
        return nullptr;
    };
    if (display == EGL_NO_DISPLAY) return fail("eglGetPlatformDisplayEXT");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return fail("eglInitialize");
    if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
        attempts.push_back("EGL " + what + ": no EGL_KHR_surfaceless_context");
        eglTerminate(display);
        return nullptr;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) return fail("eglBindAPI(EGL_OPENGL_API)");

    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    if (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount == 0) {
        // A context needs no config where EGL_KHR_no_config_context is offered.
        config = EGL_NO_CONFIG_KHR;
    }
    // 4.5 core: a 4.6 request fails on Mesa 22's llvmpipe, and Nacre uses nothing past 4.5.
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        4,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        5,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_CONTEXT_OPENGL_DEBUG,
                                        debug ? EGL_TRUE : EGL_FALSE,
                                        EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) return fail("eglCreateContext(4.5 core)");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        return fail("eglMakeCurrent(EGL_NO_SURFACE)");
    }
    auto result = std::make_unique<EglContext>(display, context, "EGL " + what);
    loadGlFunctions(reinterpret_cast<void* (*)(const char*)>(&eglGetProcAddress), ("EGL " + what).c_str());
    return result;
}

} // namespace

std::unique_ptr<HeadlessContext> createEglContext(bool debug, std::vector<std::string>& attempts) {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (!getPlatformDisplay) {
        attempts.push_back("EGL: eglGetPlatformDisplayEXT is not available (" + eglErrorName(eglGetError()) +
                           ")");
        return nullptr;
    }
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);

    std::vector<EGLDeviceEXT> hardware, software;
    if (queryDevices && queryDeviceString && hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (queryDevices(16, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                const char* deviceExtensions = queryDeviceString(devices[i], EGL_EXTENSIONS);
                (hasExtension(deviceExtensions, "EGL_MESA_device_software") ? software : hardware)
                    .push_back(devices[i]);
            }
        } else {
            attempts.push_back("EGL device platform: eglQueryDevicesEXT failed (" +
                               eglErrorName(eglGetError()) + ")");
        }
    } else {
        attempts.push_back("EGL device platform: EGL_EXT_platform_device is not offered");
    }

    for (std::size_t i = 0; i < hardware.size(); ++i) {
        EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, hardware[i], nullptr);
        if (auto context = tryDisplay(display, "device " + std::to_string(i), debug, attempts))
            return context;
    }
    if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (auto context = tryDisplay(display, "surfaceless (Mesa)", debug, attempts)) return context;
    } else {
        attempts.push_back("EGL surfaceless: EGL_MESA_platform_surfaceless is not offered");
    }
    for (std::size_t i = 0; i < software.size(); ++i) {
        EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, software[i], nullptr);
        if (auto context = tryDisplay(display, "software device " + std::to_string(i), debug, attempts))
            return context;
    }
    if (hardware.empty() && software.empty() &&
        !hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
        attempts.push_back("EGL: no display to try");
    return nullptr;
}

} // namespace nacre::gl::detail
