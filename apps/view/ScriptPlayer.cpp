#include "view/ScriptPlayer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>

namespace nacre::view {

void ScriptPlayer::play(const ScriptEvent& event) {
    ViewState& state = viewer_.state();
    if (event.verb == "orbit")
        input_.orbit(event.number(0), event.number(1));
    else if (event.verb == "pan")
        input_.pan(event.number(0), event.number(1));
    else if (event.verb == "zoom")
        input_.zoom(event.number(0));
    else if (event.verb == "exposure") {
        state.settings.exposureEv = static_cast<float>(event.number(0));
        viewer_.changed();
    } else if (event.verb == "camera")
        viewer_.useSceneCamera(static_cast<int>(event.number(0)));
    else if (event.verb == "cursor")
        viewer_.setCursor(event.number(0), event.number(1));
    else if (event.verb == "fly")
        input_.fly(event.number(0), event.number(1), event.number(2));
    else if (event.verb == "frame") {
        viewer_.changed();
        viewer_.drawFrame();
    } else if (event.verb == "drop") {
        for (const auto& file : event.arguments) viewer_.dropped(file);
    } else if (event.verb == "wait-shaders")
        waitForShaders(event.number(0));
    else if (event.verb == "light") {
        SceneState* scene = viewer_.scene();
        editLight(scene ? &scene->lights : nullptr, event);
        viewer_.changed();
    } else if (event.verb == "animation" || event.verb == "time" || event.verb == "play" ||
               event.verb == "pause" || event.verb == "speed") {
        playAnimationEvent(event);
    } else if (event.verb == "weight") {
        viewer_.setMorphWeight(event);
    } else if (event.verb == "variant") {
        if (!viewer_.scene()) throw ScriptError("line " + std::to_string(event.line) + ": variant: no scene");
        try {
            viewer_.selectMaterialVariant(event.arguments[0]);
        } catch (const scene::LoadError& error) {
            throw ScriptError("line " + std::to_string(event.line) + ": variant: " + error.what());
        }
    } else if (event.verb == "bvh-depth") {
        state.overlaySettings.maxDepth = static_cast<int>(event.number(0));
        viewer_.changed();
    } else if (event.verb == "view" || event.verb == "tonemap" || event.verb == "key") {
        const std::string& name = event.arguments[0];
        if (event.verb == "view") {
            const auto index = viewFromName(name);
            if (!index)
                throw ScriptError("line " + std::to_string(event.line) + ": unknown view '" + name + "'");
            state.view = *index;
        } else if (event.verb == "tonemap") {
            const auto tonemap = render::parseTonemap(name);
            if (!tonemap)
                throw ScriptError("line " + std::to_string(event.line) + ": unknown tone map '" + name + "'");
            state.settings.tonemap = *tonemap;
        } else {
            if (name.size() != 1 ||
                !((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= '1' && name[0] <= '9')))
                throw ScriptError("line " + std::to_string(event.line) + ": unknown key '" + name + "'");
            input_.key(name[0] >= 'A' ? GLFW_KEY_A + (name[0] - 'A') : GLFW_KEY_1 + (name[0] - '1'));
        }
        viewer_.changed();
    }
}

// The panel's Animation controls. A scene without animations takes them and shows its rest pose
// (as nacre-shot --time does for such a scene); `animation` names one the scene must have.
void ScriptPlayer::playAnimationEvent(const ScriptEvent& event) {
    AnimationPlayer* animation = viewer_.animation();
    if (!animation)
        throw ScriptError("line " + std::to_string(event.line) + ": " + event.verb + ": no scene");
    if (event.verb == "animation") {
        std::string name = event.arguments[0]; // a name may hold spaces: the words joined again
        for (std::size_t i = 1; i < event.arguments.size(); ++i) name += " " + event.arguments[i];
        try {
            animation->select(scene::parseAnimationSelection(viewer_.scene()->loaded.scene, name));
        } catch (const std::invalid_argument& error) {
            throw ScriptError("line " + std::to_string(event.line) + ": animation: " + error.what());
        }
    } else if (event.verb == "time") {
        animation->setTime(event.number(0));
    } else if (event.verb == "play") {
        animation->play();
    } else if (event.verb == "pause") {
        animation->pause();
    } else {
        animation->setSpeed(event.number(0));
    }
    viewer_.applyPose(); // what follows (a camera, a pick) sees the new pose
    viewer_.changed();
}

void ScriptPlayer::waitForShaders(double seconds) {
    viewer_.changed();
    viewer_.drawFrame();
    std::cerr << "nacre-view: waiting for a change under " << shaders_.root().string() << std::endl;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
        if (shaders_.changed()) {
            viewer_.reloadShaders(shaders_.environmentTouched());
            return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::cerr << "nacre-view: no shader changed in " << seconds << " s\n";
}

} // namespace nacre::view
