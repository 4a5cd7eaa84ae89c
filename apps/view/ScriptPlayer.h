#pragma once
// Plays a --script's events (parsed by Script.h) on the viewer, through the handlers the mouse and
// the keyboard use (Input.h), the light edits (LightEdits.h), the animation player
// (AnimationPlayer.h) and the shader watcher (ShaderWatcher.h): a scripted run does what the same
// input in the window would.

#include "view/Input.h"
#include "view/Script.h"
#include "view/ShaderWatcher.h"
#include "view/Viewer.h"

namespace nacre::view {

class ScriptPlayer {
  public:
    ScriptPlayer(Viewer& viewer, Input& input, ShaderWatcher& shaders)
        : viewer_(viewer), input_(input), shaders_(shaders) {}

    // Throws ScriptError for a bad argument (an unknown view, tone map, key or light).
    void play(const ScriptEvent& event);

  private:
    // wait-shaders S: draws a frame, then waits up to S seconds for a shader file to change and
    // reloads the shaders.
    void waitForShaders(double seconds);
    // animation, time, play, pause, speed: the scene's AnimationPlayer.
    void playAnimationEvent(const ScriptEvent& event);

    Viewer& viewer_;
    Input& input_;
    ShaderWatcher& shaders_;
};

} // namespace nacre::view
