#pragma once
// The scene's animations as the viewer plays them (the panel's Animation section, a script's
// `animation`, `time`, `play`, `pause`, `speed` and `weight` events): which animation, the current
// time, play or pause, the speed, and the morph weights edited by hand. It writes the pose into the
// scene's nodes; the viewer flattens the scene again and hands the new pose to the GpuScene
// (Viewer::applyPose). See docs/viewer.md, "Animation".
//
// Every pose starts from the nodes as loaded (the rest pose), so that the pose at a time depends on
// that time and the selection only, as nacre-shot's --time and --animation pose a freshly loaded
// scene: switching from "all" to one animation leaves no node where another animation put it.

#include "scene/Animation.h"
#include "scene/Scene.h"

#include <map>
#include <utility>
#include <vector>

namespace nacre::view {

class AnimationPlayer {
  public:
    // The frames per second of scripted mode's clock: a scripted frame plays 1/60 s times the speed.
    static constexpr double SCRIPTED_FPS = 60.0;

    AnimationPlayer() = default;
    // Keeps `scene`'s nodes as the rest pose; `scene` must outlive the player. Paused at the
    // selection's start, showing the rest pose until a time is set or playing starts.
    AnimationPlayer(scene::Scene& scene, const scene::AnimationSelection& selection);

    bool hasAnimations() const { return scene_ && !scene_->animations.empty(); }
    const scene::AnimationSelection& selection() const { return selection_; }
    // The selected animation's [start, end]; "all": the earliest start to the latest end.
    std::pair<double, double> span() const;
    double time() const { return time_; }
    bool playing() const { return playing_; }
    double speed() const { return speed_; }
    // False while the scene shows its rest pose (no time set, never played): nacre-shot without --time.
    bool posed() const { return posed_; }

    // Poses at the current time with the new selection (playing, the time wraps into its span).
    void select(const scene::AnimationSelection& selection);
    // Pauses, and poses at `seconds` as given: not wrapped, so that `time 5` past the last key shows the
    // last key's pose, as nacre-shot --time 5 does (the samplers clamp).
    void setTime(double seconds);
    void play();
    void pause();
    void setSpeed(double factor); // > 0
    // While playing: the time moves on by `seconds` of wall clock times the speed, wrapped over span().
    void advance(double seconds);
    // While playing: one scripted frame. The time is the start time plus frames * speed / SCRIPTED_FPS,
    // a product rather than a running sum, so that 30 frames from 0.5 s at speed 1 are 1 s exactly.
    void step();

    // The node's morph weights set by hand, one per target: they hold until the selected animation
    // writes that node's weights again (the next pose, when one of its channels animates them).
    void setWeights(int node, std::vector<double> weights);

    // Writes what changed since the last call into the scene's nodes (the pose, or only edited weights);
    // returns whether anything did: then the caller flattens the scene and sets the GpuScene's pose.
    bool update();

  private:
    void moveTo(double seconds); // the playhead, wrapped over span(); a pose is due
    bool animatesWeights(int node) const;
    void pose();

    scene::Scene* scene_ = nullptr;
    std::vector<scene::Node> rest_;
    scene::AnimationSelection selection_;
    double time_ = 0.0;
    double speed_ = 1.0;
    bool playing_ = false;
    bool posed_ = false;
    // step(): the time and the frame count since playing started or the time or speed was set.
    double stepOrigin_ = 0.0;
    long long steps_ = 0;
    std::map<int, std::vector<double>> weightEdits_; // node -> its weights set by hand
    bool poseDue_ = false, weightsDue_ = false;
};

} // namespace nacre::view
