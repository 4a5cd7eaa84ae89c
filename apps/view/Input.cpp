#include "view/Input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <algorithm>
#include <imgui.h>

namespace nacre::view {

void Input::orbit(double dx, double dy) {
    if (flyMode_)
        viewer_.camera().look(dx, dy);
    else
        viewer_.camera().orbit(dx, dy);
    viewer_.changed();
}

void Input::pan(double dx, double dy) {
    viewer_.camera().pan(dx, dy, viewer_.window().framebufferSize().second);
    viewer_.changed();
}

void Input::zoom(double steps) {
    viewer_.camera().zoom(steps);
    viewer_.changed();
}

void Input::fly(double forward, double right, double up) {
    viewer_.camera().fly(forward, right, up);
    viewer_.changed();
}

void Input::key(int glfwKey) {
    ViewState& state = viewer_.state();
    if (flyMode_ && flyDirection(glfwKey)) {
        const glm::dvec3 d = *flyDirection(glfwKey) * flyStep();
        fly(d.x, d.y, d.z);
    } else if (glfwKey == GLFW_KEY_G) {
        flyMode_ = !flyMode_;
        viewer_.touched();
    } else if (glfwKey == GLFW_KEY_F) {
        viewer_.frameScene();
    } else if (glfwKey == GLFW_KEY_R) {
        viewer_.useCommandLineCamera();
    } else if (glfwKey == GLFW_KEY_C) {
        viewer_.nextSceneCamera();
    } else if (glfwKey == GLFW_KEY_P) {
        viewer_.requestScreenshot();
    } else if (glfwKey == GLFW_KEY_H) {
        state.panelVisible = !state.panelVisible;
        viewer_.changed();
    } else if (glfwKey == GLFW_KEY_B) {
        state.overlayOn = !state.overlayOn;
        viewer_.changed();
    } else if (glfwKey == GLFW_KEY_L) {
        viewer_.toggleCullingLock();
    } else if (glfwKey == GLFW_KEY_ESCAPE) {
        viewer_.window().requestClose();
    } else if (glfwKey >= GLFW_KEY_1 && glfwKey <= GLFW_KEY_9) {
        state.view = glfwKey - GLFW_KEY_1;
        viewer_.changed();
    }
}

std::optional<glm::dvec3> Input::flyDirection(int glfwKey) {
    switch (glfwKey) {
    case GLFW_KEY_W:
        return glm::dvec3(1, 0, 0);
    case GLFW_KEY_S:
        return glm::dvec3(-1, 0, 0);
    case GLFW_KEY_D:
        return glm::dvec3(0, 1, 0);
    case GLFW_KEY_A:
        return glm::dvec3(0, -1, 0);
    case GLFW_KEY_E:
        return glm::dvec3(0, 0, 1);
    case GLFW_KEY_Q:
        return glm::dvec3(0, 0, -1);
    default:
        return std::nullopt;
    }
}

double Input::flyStep() const {
    const SceneState* scene = viewer_.scene();
    if (!scene) return 0.1;
    const auto& flat = scene->loaded.flat;
    const double diagonal =
        flat.boundsMin.x <= flat.boundsMax.x ? glm::length(flat.boundsMax - flat.boundsMin) : 1.0;
    return std::max(diagonal, 1e-3) * 0.02;
}

void Input::flyHeldKeys() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::min(std::chrono::duration<double>(now - lastFlyTime_).count(), 0.1);
    lastFlyTime_ = now;
    if (!flyMode_ || ImGui::GetCurrentContext() == nullptr || ImGui::GetIO().WantCaptureKeyboard) return;
    glm::dvec3 move(0.0);
    for (int key : {GLFW_KEY_W, GLFW_KEY_S, GLFW_KEY_A, GLFW_KEY_D, GLFW_KEY_E, GLFW_KEY_Q})
        if (glfwGetKey(viewer_.window().handle(), key) == GLFW_PRESS) move += *flyDirection(key);
    if (move == glm::dvec3(0.0)) return;
    move *= flyStep() * 12.5 * seconds;
    fly(move.x, move.y, move.z);
}

std::vector<std::filesystem::path> Input::takeDropped() {
    std::vector<std::filesystem::path> files = std::move(dropped_);
    dropped_.clear();
    return files;
}

Input& Input::of(GLFWwindow* window) {
    return *static_cast<Input*>(glfwGetWindowUserPointer(window));
}

void Input::installCallbacks(GLFWwindow* window) {
    glfwSetWindowUserPointer(window, this);
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
        Input& input = of(w);
        const double dx = x - input.lastX_, dy = y - input.lastY_;
        input.lastX_ = x;
        input.lastY_ = y;
        if (input.orbiting_)
            input.orbit(dx, dy);
        else if (input.panning_)
            input.pan(dx, dy);
        int windowWidth = 0, windowHeight = 0, fbWidth = 0, fbHeight = 0;
        glfwGetWindowSize(w, &windowWidth, &windowHeight);
        glfwGetFramebufferSize(w, &fbWidth, &fbHeight);
        if (windowWidth > 0 && windowHeight > 0) // window coordinates to framebuffer pixels (HiDPI)
            input.viewer_.setCursor(x * fbWidth / windowWidth, y * fbHeight / windowHeight);
    });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
        Input& input = of(w);
        input.viewer_.touched();
        const bool press = action == GLFW_PRESS;
        if (press && ImGui::GetIO().WantCaptureMouse) return;
        if (button == GLFW_MOUSE_BUTTON_LEFT) {
            const bool pan = (mods & GLFW_MOD_SHIFT) != 0;
            input.orbiting_ = press && !pan;
            input.panning_ = press && pan;
        } else if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
            input.panning_ = press;
            input.orbiting_ = false;
        }
        glfwGetCursorPos(w, &input.lastX_, &input.lastY_);
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double y) {
        if (ImGui::GetIO().WantCaptureMouse) return of(w).viewer_.touched();
        of(w).zoom(y);
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        of(w).viewer_.touched();
        if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
        of(w).key(key);
    });
    glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
        for (int i = 0; i < count; ++i) of(w).dropped_.emplace_back(paths[i]);
        of(w).viewer_.touched();
    });
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { of(w).viewer_.changed(); });
    glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { of(w).viewer_.touched(); });
    glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int) { of(w).viewer_.touched(); });
}

} // namespace nacre::view
