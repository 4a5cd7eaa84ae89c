#include "view/Panel.h"

#include "shading/ShIrradiance.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <set>
#include <string>

namespace nacre::view {
namespace {
constexpr std::array<const char*, 3> TONEMAP_NAMES = {"none", "neutral", "aces"}; // render::Tonemap order
constexpr std::array<const char*, 2> POST_AA_NAMES = {"none", "fxaa"};            // render::PostAa order
} // namespace

void Panel::draw() {
    ViewState& state = viewer_.state();
    const render::FrameStats& stats = viewer_.stats();
    const SceneState* scene = viewer_.scene();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin("nacre-view");
    if (scene)
        ImGui::TextUnformatted(scene->file.filename().string().c_str());
    else
        ImGui::TextColored(ImVec4(1, 0.9f, 0.4f, 1),
                           "no scene: drop a glTF file (.gltf, .glb) on this window");
    if (!viewer_.error().empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", viewer_.error().c_str());
    if (!viewer_.shaderError().empty())
        ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", viewer_.shaderError().c_str());
    if (!viewer_.message().empty()) ImGui::TextUnformatted(viewer_.message().c_str());
    const auto [imageWidth, imageHeight] = viewer_.imageSize();
    ImGui::Text("%dx%d  frame %.2f ms (%.0f fps if every frame rendered)", imageWidth, imageHeight,
                stats.frameMs, stats.frameMs > 0 ? 1000.0 / stats.frameMs : 0.0);
    ImGui::Text("cull %.3f ms", stats.cullMs);
    if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("GPU ms");
        ImGui::TableSetupColumn("CPU ms");
        ImGui::TableHeadersRow();
        for (const auto& pass : stats.passes) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(pass.name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", pass.gpuMs);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", pass.cpuMs);
        }
        ImGui::EndTable();
    }
    ImGui::Text("objects %zu drawn / %zu (%zu culled)", stats.objectsVisible, stats.objectsTotal,
                stats.objectsTotal - stats.objectsVisible);
    ImGui::Text("triangles %zu  draw calls %zu  lights %zu", stats.triangles, stats.drawCalls,
                stats.lightsTotal);
    if (viewer_.stillSamples() > 1)
        ImGui::Text("samples %d / %d", viewer_.samplesShown(), viewer_.stillSamples());
    int view = state.view;
    if (ImGui::Combo("view", &view, VIEW_NAMES.data(), static_cast<int>(VIEW_NAMES.size()))) {
        state.view = view;
        viewer_.changed();
    }
    drawLegend();
    if (ImGui::SliderFloat("exposure EV", &state.settings.exposureEv, -10.0f, 10.0f)) viewer_.changed();
    int tonemap = static_cast<int>(state.settings.tonemap);
    if (ImGui::Combo("tone map", &tonemap, TONEMAP_NAMES.data(), static_cast<int>(TONEMAP_NAMES.size()))) {
        state.settings.tonemap = static_cast<render::Tonemap>(tonemap);
        viewer_.changed();
    }
    int postAa = static_cast<int>(state.settings.postAa);
    if (ImGui::Combo("anti-aliasing", &postAa, POST_AA_NAMES.data(),
                     static_cast<int>(POST_AA_NAMES.size()))) {
        state.settings.postAa = static_cast<render::PostAa>(postAa);
        viewer_.changed();
    }
    if (viewer_.hasEnvironmentMap()) {
        bool rebuild = ImGui::Checkbox("environment", &state.environmentOn);
        ImGui::SliderFloat("env intensity", &state.environmentSettings.intensity, 0.0f, 10.0f);
        rebuild |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SliderFloat("env rotation", &state.environmentSettings.rotationDegrees, -180.0f, 180.0f);
        rebuild |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SliderInt("SH order", &state.environmentSettings.shOrder, 0, 8);
        rebuild |= ImGui::IsItemDeactivatedAfterEdit();
        if (viewer_.environment())
            ImGui::Text("SH window %s", shading::shWindowName(viewer_.environment()->stats().window.type));
        if (rebuild) {
            viewer_.rebuildEnvironment();
            viewer_.changed();
        }
    } else {
        ImGui::TextUnformatted("no environment (--env FILE)");
    }
    drawAnimation();
    drawMaterialVariants();
    drawMorphWeights();
    drawPick();
    drawLights();
    drawCulling();
    const auto& target = viewer_.camera().target();
    ImGui::Text("target %.3g %.3g %.3g  distance %.3g", target.x, target.y, target.z,
                viewer_.camera().distance());
    if (input_.flyMode()) ImGui::TextUnformatted("fly mode (G): WASD move, E/Q up/down, drag looks");
    ImGui::TextUnformatted(
        "F frame  R reset  C camera  G fly  1-9 view  B boxes  L freeze culling  P screenshot  H panel");
    ImGui::End();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (ImGui::GetIO().WantCaptureMouse) viewer_.touched();
}

void Panel::drawLegend() {
    const int view = viewer_.state().view;
    const ChannelRange& range = viewer_.channelRange();
    const render::FrameStats& stats = viewer_.stats();
    if (view == 0 || !range.ranged) return;
    const auto aov = static_cast<render::Aov>(view - 1);
    if (aov == render::Aov::LightCount) {
        ImGui::Text("lights per pixel: 0");
        ImGui::SameLine();
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const float width = 120.0f * ImGui::GetIO().FontGlobalScale, height = ImGui::GetTextLineHeight();
        ImDrawList* draw = ImGui::GetWindowDrawList();
        constexpr int STEPS = 10;
        for (int i = 0; i < STEPS; ++i) {
            const auto a = heatRamp(static_cast<float>(i) / STEPS);
            const auto b = heatRamp(static_cast<float>(i + 1) / STEPS);
            const ImU32 left = IM_COL32(a[0], a[1], a[2], 255), right = IM_COL32(b[0], b[1], b[2], 255);
            draw->AddRectFilledMultiColor(ImVec2(at.x + width * i / STEPS, at.y),
                                          ImVec2(at.x + width * (i + 1) / STEPS, at.y + height), left, right,
                                          right, left);
        }
        ImGui::Dummy(ImVec2(width, height));
        ImGui::SameLine();
        ImGui::Text("%.0f (the frame's most)", range.hi[0]);
        ImGui::Text("light culling %s, mean %.2f, max %zu per pixel", stats.lightCulling.c_str(),
                    stats.lightsPerPixelMean, stats.lightsPerPixelMax);
    } else if (aov == render::Aov::Depth) {
        ImGui::Text("depth %.4g to %.4g", range.lo[0], range.hi[0]);
    } else {
        ImGui::Text("x %.4g..%.4g  y %.4g..%.4g  z %.4g..%.4g", range.lo[0], range.hi[0], range.lo[1],
                    range.hi[1], range.lo[2], range.hi[2]);
    }
}

// KHR_materials_variants: one button a variant, and the file's defaults.
void Panel::drawMaterialVariants() {
    SceneState* scene = viewer_.scene();
    if (!scene || scene->loaded.scene.materialVariants.empty() ||
        !ImGui::CollapsingHeader("material variants", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    if (ImGui::RadioButton("default", !scene->variant)) viewer_.selectMaterialVariant("default");
    const auto& names = scene->loaded.scene.materialVariants;
    for (std::size_t v = 0; v < names.size(); ++v)
        if (ImGui::RadioButton(names[v].c_str(), scene->variant == static_cast<int>(v)))
            viewer_.selectMaterialVariant(std::to_string(v));
}

void Panel::drawAnimation() {
    AnimationPlayer* animation = viewer_.animation();
    if (!animation || !animation->hasAnimations() ||
        !ImGui::CollapsingHeader("animation", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    drawAnimationList(*animation);
    if (ImGui::Button(animation->playing() ? "pause" : "play")) {
        if (animation->playing())
            animation->pause();
        else
            animation->play();
        viewer_.touched();
    }
    ImGui::SameLine();
    ImGui::Text("%.3f s%s", animation->time(), animation->posed() ? "" : " (rest pose)");
    // Scrubbing pauses: the slider's time is the time shown, not one the clock moves on from.
    const auto [start, end] = animation->span();
    double time = std::clamp(animation->time(), start, end);
    if (ImGui::SliderScalar("time", ImGuiDataType_Double, &time, &start, &end, "%.3f s")) {
        animation->setTime(time);
        viewer_.touched();
    }
    constexpr double SLOWEST = 0.1, FASTEST = 4.0;
    double speed = animation->speed();
    if (ImGui::SliderScalar("speed", ImGuiDataType_Double, &speed, &SLOWEST, &FASTEST, "%.2fx",
                            ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
        animation->setSpeed(speed);
}

void Panel::drawAnimationList(AnimationPlayer& animation) {
    const auto& animations = viewer_.scene()->loaded.scene.animations;
    const auto label = [&](int index) {
        if (index < 0) return std::string("all");
        const std::string& name = animations[static_cast<std::size_t>(index)].name;
        return std::to_string(index) + " " + (name.empty() ? "(unnamed)" : name);
    };
    const scene::AnimationSelection selected = animation.selection();
    if (!ImGui::BeginCombo("animation", label(selected.all ? -1 : selected.index).c_str())) return;
    for (int index = -1; index < static_cast<int>(animations.size()); ++index) {
        const bool current = index < 0 ? selected.all : !selected.all && selected.index == index;
        if (ImGui::Selectable(label(index).c_str(), current) && !current) {
            animation.select(index < 0 ? scene::AnimationSelection{}
                                       : scene::AnimationSelection{false, index});
            viewer_.touched();
        }
    }
    ImGui::EndCombo();
}

// An edited weight holds until the selected animation writes that node's weights again (at once while
// playing, when its channels animate them; AnimationPlayer::setWeights).
void Panel::drawMorphWeights() {
    SceneState* scene = viewer_.scene();
    if (!scene) return;
    const auto& meshes = scene->loaded.flat.meshes;
    const bool any = std::any_of(meshes.begin(), meshes.end(),
                                 [](const auto& instance) { return !instance.morphWeights.empty(); });
    if (!any || !ImGui::CollapsingHeader("morph weights")) return;
    const app::PickResult* pick = viewer_.picked();
    const int underCursor = pick && *pick ? pick->node : -1;
    std::set<int> shown; // an instanced node's instances share its weights
    for (const auto& instance : meshes) {
        if (instance.morphWeights.empty() || !shown.insert(instance.node).second) continue;
        const std::string& name = scene->loaded.scene.nodes.at(static_cast<std::size_t>(instance.node)).name;
        ImGui::PushID(instance.node);
        ImGui::Text("node %d %s%s", instance.node, name.empty() ? "(unnamed)" : name.c_str(),
                    instance.node == underCursor ? "  (under the cursor)" : "");
        std::vector<double> weights = instance.morphWeights;
        bool edited = false;
        constexpr double LEAST = 0.0, MOST = 1.0; // ctrl+click types a weight outside 0..1
        for (std::size_t k = 0; k < weights.size(); ++k) {
            char label[32];
            std::snprintf(label, sizeof label, "target %zu", k);
            edited |= ImGui::SliderScalar(label, ImGuiDataType_Double, &weights[k], &LEAST, &MOST, "%.3f");
        }
        if (edited) {
            scene->animation.setWeights(instance.node, std::move(weights));
            viewer_.touched();
        }
        ImGui::PopID();
    }
}

void Panel::drawPick() {
    if (!ImGui::CollapsingHeader("under the cursor", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const app::PickResult* pick = viewer_.picked();
    if (!pick) return ImGui::TextUnformatted(viewer_.scene() ? "(move the cursor over the image)" : "-");
    if (!*pick) return ImGui::TextUnformatted("nothing");
    ImGui::Text("node %d %s", pick->node, pick->nodeName.c_str());
    ImGui::Text("mesh %d %s, primitive %d", pick->mesh, pick->meshName.c_str(), pick->primitive);
    ImGui::Text("material %d %s", pick->material, pick->materialName.c_str());
    for (const auto& line : app::describeMaterial(*pick->materialData)) ImGui::BulletText("%s", line.c_str());
    ImGui::Text("at %.4g %.4g %.4g, %.4g away", pick->position.x, pick->position.y, pick->position.z,
                pick->hit.distance);
}

void Panel::drawLights() {
    SceneState* scene = viewer_.scene();
    if (!scene || !ImGui::CollapsingHeader("lights")) return;
    if (scene->lights.empty()) ImGui::TextUnformatted(lightsTotalText().c_str());
    for (std::size_t i = 0; i < scene->lights.size(); ++i) {
        LightEdit& light = scene->lights[i];
        ImGui::PushID(static_cast<int>(i));
        ImGui::Text("%zu %s (%s)", i, light.name.empty() ? "(unnamed)" : light.name.c_str(),
                    lightTypeName(light.type));
        bool edited = ImGui::ColorEdit3("color", &light.color.x);
        edited |= ImGui::DragFloat("intensity", &light.intensity, 0.01f * std::max(light.intensity, 1.0f),
                                   0.0f, 1e9f);
        if (light.type != scene::Light::Type::Directional) {
            edited |= ImGui::DragFloat("range (0: infinite)", &light.range, 0.05f, 0.0f, 1e9f);
            if (ImGui::DragScalarN("position", ImGuiDataType_Double, &light.position.x, 3,
                                   static_cast<float>(input_.flyStep() * 0.5), nullptr, nullptr, "%.3f"))
                edited = light.placed = true; // it no longer follows its node's pose
        }
        if (light.type != scene::Light::Type::Point) {
            glm::dvec3 direction = light.direction;
            if (ImGui::DragScalarN("direction", ImGuiDataType_Double, &direction.x, 3, 0.01f, nullptr,
                                   nullptr, "%.3f") &&
                glm::length(direction) > 0.0) {
                light.direction = glm::normalize(direction);
                edited = light.placed = true;
            }
        }
        if (light.type == scene::Light::Type::Spot) {
            edited |= ImGui::SliderAngle("inner cone", &light.innerCone, 0.0f, 90.0f);
            edited |= ImGui::SliderAngle("outer cone", &light.outerCone, 0.0f, 90.0f);
        }
        if (edited) {
            light.intensity = std::max(light.intensity, 0.0f);
            light.range = std::max(light.range, 0.0f);
            clampCones(light);
            viewer_.changed();
        }
        ImGui::PopID();
    }
}

void Panel::drawCulling() {
    ViewState& state = viewer_.state();
    if (!viewer_.scene() || !ImGui::CollapsingHeader("culling")) return;
    if (ImGui::Checkbox("BVH and object boxes (B)", &state.overlayOn)) viewer_.changed();
    bool locked = state.cullingLock.has_value();
    if (ImGui::Checkbox("freeze the culling camera (L)", &locked)) {
        if (locked)
            state.cullingLock = viewer_.camera().view();
        else
            state.cullingLock.reset();
        viewer_.changed();
    }
    render::CullingOverlaySettings& overlay = state.overlaySettings;
    if (ImGui::Checkbox("node boxes", &overlay.nodes)) viewer_.changed();
    ImGui::SameLine();
    if (ImGui::Checkbox("object boxes", &overlay.objects)) viewer_.changed();
    ImGui::SameLine();
    if (ImGui::Checkbox("frustum", &overlay.frustum)) viewer_.changed();
    if (ImGui::SliderInt("BVH depth", &overlay.maxDepth, -1, 32, overlay.maxDepth < 0 ? "all" : "%d"))
        viewer_.changed();
    if (const render::CullingOverlayStats* drawn = viewer_.overlayStats())
        ImGui::Text("%zu visible (green), %zu culled (red); %zu nodes drawn, tree depth %zu",
                    drawn->objectsVisible, drawn->objectsCulled, drawn->nodesDrawn, drawn->treeDepth);
    if (state.cullingLock)
        ImGui::TextUnformatted("frozen: the image shows only what the frozen frustum (white) keeps");
}

std::string Panel::lightsTotalText() const {
    return viewer_.options().shot.defaultLight && !viewer_.environment()
               ? "no glTF light: the default light follows the camera"
               : "no lights";
}

} // namespace nacre::view
