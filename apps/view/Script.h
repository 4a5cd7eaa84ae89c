#pragma once
// --script FILE: input events the scripted mode plays before its frames, one a line ('#' starts a
// comment). They go through the same handlers as the mouse and the keyboard (docs/viewer.md):
//   orbit DX DY      a left drag of DX, DY pixels
//   pan DX DY        a middle drag
//   zoom STEPS       wheel steps (> 0: closer)
//   key NAME         a key press: F R C P H G B L, W A S D E Q, 1-9 (as in the window)
//   view NAME        final position normal albedo roughness metallic depth emissive light-count
//   exposure EV      tonemap neutral|aces|none      camera N (a glTF camera)
//   cursor X Y       the cursor at framebuffer pixel X, Y (what is under it: the panel, --print-pick)
//   light I intensity V | color R G B | range R | position X Y Z | direction X Y Z | cone INNER OUTER
//                    edit light I (the panel's list); world units, cone angles in degrees
//   bvh-depth N      the culling overlay's deepest BVH level drawn (-1: all)
//   fly F R U        fly mode's move: F forward, R right, U up, in world units
//   drop FILE...     files dropped on the window (what GLFW's drop callback queues): each replaces the
//                    scene, or leaves it, with the error shown, when it fails to load
//   animation N|NAME|all  which animation plays (the panel's list); poses at the current time
//   time T           the animations' pose at T seconds (not wrapped: past the end, the last key's), paused
//   play, pause      play from the current time, or stop; a scripted frame plays 1/60 s times the speed
//   speed S          the playback speed, S > 0 (1: real time)
//   weight NODE K W  morph weight K of node NODE set to W, until the animation writes that node's weights
//   variant NAME|N|default  the KHR_materials_variants variant drawn (default: the file's materials)
//   frame            draw one frame now
//   wait-shaders S   draw a frame, then wait up to S seconds for a file of the shader folder to change
//                    and reload the shaders (the tests' hook into the change poll)

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace nacre::view {

struct ScriptEvent {
    std::string verb;
    std::vector<std::string> arguments;
    int line = 0;
    double number(std::size_t index) const; // throws ScriptError
};

class ScriptError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Throws ScriptError naming the file and line for an unreadable file, an unknown verb, a wrong
// argument count, or an argument that must be a number and is not (or a speed that is not > 0): found
// before the window opens.
std::vector<ScriptEvent> readScript(const std::filesystem::path& file);

} // namespace nacre::view
