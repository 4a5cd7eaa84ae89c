#pragma once
// The scene's lights as the viewer edits them (the panel's light list, a script's `light` events):
// one LightEdit per light instance, in FlatScene::lights order, which is the LightSet's order.
// Unedited, the edits give the LightSet nacre-shot makes, bit for bit; applied, they replace each
// light's intensity, range, position, direction and cones in the frame's LightSet. A light whose
// position or direction was not edited follows its node as the animation poses it (followPose).

#include "common/SceneLoading.h"
#include "render/CameraView.h"
#include "render/LightData.h"
#include "view/Script.h"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace nacre::view {

struct LightEdit {
    std::string name;
    scene::Light::Type type = scene::Light::Type::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f; // <= 0: infinite
    // World position and the direction the light points to, as lightsFromScene derives them from the
    // node (-Z of its frame); cone angles in radians (spot), glTF's 0 <= inner <= outer <= pi/2.
    glm::dvec3 position{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    float innerCone = 0.0f, outerCone = 0.0f;
    // The position or the direction was edited: the light stays there, whatever its node's pose.
    bool placed = false;
};

// The loaded scene's lights, unedited.
std::vector<LightEdit> lightEditsOf(const app::LoadedScene& loaded);

// The lights not `placed` take their position and direction from the posed flat scene (the same
// instances, in the same order, as the edits were made from), as lightsFromScene would.
void followPose(std::vector<LightEdit>& edits, const scene::FlatScene& flat);

// Writes the edits over `set` (lightsFromScene's, seen from `view`), light by light.
void applyLightEdits(render::LightSet& set, const std::vector<LightEdit>& edits,
                     const render::CameraView& view);

// glTF's bounds (KHR_lights_punctual): 0 <= inner <= outer <= pi/2.
void clampCones(LightEdit& light);

const char* lightTypeName(scene::Light::Type type);

// A script's `light I WHAT VALUES...` (Script.h); `edits` is null without a scene. Throws ScriptError
// for a light the scene lacks, a direction of length 0 or an unknown form.
void editLight(std::vector<LightEdit>* edits, const ScriptEvent& event);

} // namespace nacre::view
