#include "view/LightEdits.h"

#include <algorithm>
#include <cmath>

namespace nacre::view {
namespace {
// As lightsFromScene computes them, so that unedited values give its LightSet bit for bit.
void placeAtNode(LightEdit& edit, const scene::LightInstance& instance) {
    edit.position = glm::dvec3(instance.world[3]);
    const glm::dvec3 back = glm::dvec3(instance.world[2]);
    edit.direction = glm::length(back) > 0.0 ? -glm::normalize(back) : glm::dvec3(0.0, 0.0, -1.0);
}
} // namespace

std::vector<LightEdit> lightEditsOf(const app::LoadedScene& loaded) {
    std::vector<LightEdit> edits;
    for (const auto& instance : loaded.flat.lights) {
        const scene::Light& light = loaded.scene.lights.at(static_cast<std::size_t>(instance.light));
        LightEdit edit{light.name, light.type, light.color, light.intensity, light.range.value_or(0.0f)};
        placeAtNode(edit, instance);
        edit.innerCone = light.innerConeAngle;
        edit.outerCone = light.outerConeAngle;
        edits.push_back(edit);
    }
    return edits;
}

void followPose(std::vector<LightEdit>& edits, const scene::FlatScene& flat) {
    for (std::size_t i = 0; i < edits.size() && i < flat.lights.size(); ++i)
        if (!edits[i].placed) placeAtNode(edits[i], flat.lights[i]);
}

void applyLightEdits(render::LightSet& set, const std::vector<LightEdit>& edits,
                     const render::CameraView& view) {
    for (std::size_t i = 0; i < set.lights.size() && i < edits.size(); ++i) {
        const LightEdit& edit = edits[i];
        set.lights[i].intensityModel =
            glm::vec4(render::radiantIntensity(edit.color, edit.intensity), set.lights[i].intensityModel.w);
        set.lights[i].positionRange = glm::vec4(glm::vec3(edit.position - view.eye), edit.range);
        set.lights[i].directionType = glm::vec4(glm::vec3(edit.direction), set.lights[i].directionType.w);
        set.lights[i].spotCones = glm::vec4(std::cos(edit.outerCone), std::cos(edit.innerCone), 0.0f, 0.0f);
    }
}

void clampCones(LightEdit& light) {
    constexpr float HALF_PI = 1.57079632679489662f;
    light.outerCone = std::clamp(light.outerCone, 0.0f, HALF_PI);
    light.innerCone = std::clamp(light.innerCone, 0.0f, light.outerCone);
}

const char* lightTypeName(scene::Light::Type type) {
    return type == scene::Light::Type::Directional ? "directional"
           : type == scene::Light::Type::Spot      ? "spot"
                                                   : "point";
}

void editLight(std::vector<LightEdit>* edits, const ScriptEvent& event) {
    const std::string where = "line " + std::to_string(event.line) + ": light: ";
    const double index = event.number(0);
    if (!edits || index < 0 || index >= static_cast<double>(edits->size()) || index != std::floor(index))
        throw ScriptError(where + "no light " + event.arguments[0] + " (the scene has " +
                          std::to_string(edits ? edits->size() : 0) + ")");
    LightEdit& light = (*edits)[static_cast<std::size_t>(index)];
    const std::string& what = event.arguments[1];
    const std::size_t count = event.arguments.size();
    if (what == "intensity" && count == 3)
        light.intensity = static_cast<float>(event.number(2));
    else if (what == "range" && count == 3)
        light.range = static_cast<float>(event.number(2));
    else if (what == "color" && count == 5)
        light.color = glm::vec3(static_cast<float>(event.number(2)), static_cast<float>(event.number(3)),
                                static_cast<float>(event.number(4)));
    else if (what == "position" && count == 5) {
        light.position = glm::dvec3(event.number(2), event.number(3), event.number(4));
        light.placed = true;
    } else if (what == "direction" && count == 5) {
        const glm::dvec3 direction(event.number(2), event.number(3), event.number(4));
        if (glm::length(direction) == 0.0) throw ScriptError(where + "a direction of length 0");
        light.direction = glm::normalize(direction);
        light.placed = true;
    } else if (what == "cone" && count == 4) {
        light.innerCone = static_cast<float>(glm::radians(event.number(2)));
        light.outerCone = static_cast<float>(glm::radians(event.number(3)));
    } else
        throw ScriptError(where + "expected 'light I intensity V', 'light I range R', 'light I color R G B', "
                                  "'light I position X Y Z', 'light I direction X Y Z' or "
                                  "'light I cone INNER OUTER' (degrees)");
    clampCones(light);
}

} // namespace nacre::view
