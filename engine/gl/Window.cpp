#include "gl/Window.h"

#include "gl/GL.h"

#define GLFW_INCLUDE_NONE // GL comes from glad (gl/GL.h), never GL/gl.h
#include <GLFW/glfw3.h>
#include <cstdlib>
#include <string>

namespace nacre::gl {
namespace {

std::string lastGlfwError;

void recordGlfwError(int code, const char* description) {
    lastGlfwError = "GLFW error " + std::to_string(code) + ": " + (description ? description : "?");
}

void* getProcAddress(const char* name) {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

} // namespace

Window::Window(const WindowOptions& options) : vsync_(options.vsync) {
    glfwSetErrorCallback(recordGlfwError);
    lastGlfwError.clear();
    if (!glfwInit())
        throw ContextError("window: GLFW could not start (is there a display? DISPLAY='" +
                           std::string(std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") +
                           "'): " + lastGlfwError);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    glfwWindowHint(GLFW_ALPHA_BITS, 8);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);            // every pass renders into the engine's own framebuffers
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE); // the display image is already sRGB-encoded
    window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string error = lastGlfwError;
        glfwTerminate();
        throw ContextError("window: no " + std::to_string(options.width) + "x" +
                           std::to_string(options.height) +
                           " window with an OpenGL 4.5 core context: " + error);
    }
    glfwMakeContextCurrent(window_);
    try {
        detail::loadGlFunctions(getProcAddress, "GLFW window");
    } catch (...) {
        glfwDestroyWindow(window_);
        glfwTerminate();
        throw;
    }
    glfwSwapInterval(vsync_ ? 1 : 0);
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

std::pair<int, int> Window::framebufferSize() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return {width, height};
}

std::pair<int, int> Window::windowSize() const {
    int width = 0, height = 0;
    glfwGetWindowSize(window_, &width, &height);
    return {width, height};
}

std::pair<float, float> Window::contentScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return {x, y};
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_) != 0;
}
void Window::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void Window::swapBuffers() {
    glfwSwapBuffers(window_);
}

void Window::setVsync(bool on) {
    vsync_ = on;
    glfwSwapInterval(on ? 1 : 0);
}

int Window::alphaBits() const {
    GLint bits = 0;
    glGetNamedFramebufferAttachmentParameteriv(0, GL_BACK_LEFT, GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE, &bits);
    return bits;
}

std::string Window::description() const {
    const char* platform = "";
#if GLFW_VERSION_MAJOR > 3 || (GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR >= 4)
    switch (glfwGetPlatform()) {
    case GLFW_PLATFORM_WAYLAND:
        platform = " Wayland";
        break;
    case GLFW_PLATFORM_X11:
        platform = " X11";
        break;
    default:
        break;
    }
#endif
    return std::string("GLFW ") + glfwGetVersionString() + platform;
}

} // namespace nacre::gl
