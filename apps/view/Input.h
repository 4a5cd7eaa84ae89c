#pragma once
// The window's input turned into the viewer's actions: GLFW's callbacks (drag, wheel, keys, dropped
// files, resizes), the key bindings, and fly mode (WASD/EQ move the eye, a drag looks about it).
// A script's events (ScriptPlayer.h) go through the same handlers, so that scripted and interactive
// input do the same.

#include "view/Viewer.h"

#include <chrono>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

struct GLFWwindow;

namespace nacre::view {

class Input {
  public:
    explicit Input(Viewer& viewer) : viewer_(viewer) {}

    // Sets the window's user pointer to this and installs the callbacks; before
    // ImGui_ImplGlfw_InitForOpenGL(window, true), which chains to them.
    void installCallbacks(GLFWwindow* window);

    // In fly mode a drag looks about the eye instead of orbiting the target.
    void orbit(double dx, double dy);
    void pan(double dx, double dy);
    void zoom(double steps);
    void fly(double forward, double right, double up);
    void key(int glfwKey); // a key press (GLFW_KEY_*)
    // Held fly keys move the camera continuously (interactive mode); before each frame.
    void flyHeldKeys();

    bool flyMode() const { return flyMode_; }
    // One key press moves 2 % of the scene's diagonal (held keys: 25 % a second).
    double flyStep() const;
    // Files dropped since the last call (the drop callback's queue).
    std::vector<std::filesystem::path> takeDropped();

  private:
    // Fly mode's keys: (forward, right, up) of one press.
    static std::optional<glm::dvec3> flyDirection(int glfwKey);
    static Input& of(GLFWwindow* window);

    Viewer& viewer_;
    bool flyMode_ = false;
    std::chrono::steady_clock::time_point lastFlyTime_;
    double lastX_ = 0.0, lastY_ = 0.0;
    bool orbiting_ = false, panning_ = false;
    std::vector<std::filesystem::path> dropped_;
};

} // namespace nacre::view
