#pragma once
// A GLFW window with a current OpenGL 4.5 core context, GL functions loaded through glad (the same
// loader the headless contexts use, so every engine library runs unchanged in it). RAII: the window,
// its context and GLFW itself live as long as the object. Only one Window may exist at a time.
// Built into nacre-view only (apps/view/CMakeLists.txt): the headless engine never links GLFW.

#include "gl/Context.h" // ContextError

#include <string>
#include <utility>

struct GLFWwindow;

namespace nacre::gl {

struct WindowOptions {
    int width = 1280; // in screen coordinates; the framebuffer may be larger on a HiDPI screen
    int height = 720;
    std::string title = "Nacre";
    bool visible = true;
    bool vsync = true;
    bool debug = true; // a KHR_debug context, as the headless ones
};

class Window {
  public:
    // Throws ContextError with GLFW's own message when no window or no 4.5 core context can be made.
    explicit Window(const WindowOptions& options);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    std::pair<int, int> framebufferSize() const;  // pixels
    std::pair<int, int> windowSize() const;       // screen coordinates
    std::pair<float, float> contentScale() const; // HiDPI scale (1 on an ordinary screen)
    bool shouldClose() const;
    void requestClose();
    void swapBuffers();
    void setVsync(bool on);
    bool vsync() const { return vsync_; }
    int alphaBits() const;           // of the default framebuffer's back buffer (0 when it has no alpha)
    std::string description() const; // "GLFW 3.3.8 X11 GLX ..."

  private:
    GLFWwindow* window_ = nullptr;
    bool vsync_ = true;
};

} // namespace nacre::gl
