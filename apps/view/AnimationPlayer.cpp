#include "view/AnimationPlayer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nacre::view {

AnimationPlayer::AnimationPlayer(scene::Scene& scene, const scene::AnimationSelection& selection)
    : scene_(&scene), rest_(scene.nodes), selection_(selection) {
    time_ = span().first;
}

std::pair<double, double> AnimationPlayer::span() const {
    if (!hasAnimations()) return {0.0, 0.0};
    if (!selection_.all) {
        const scene::Animation& animation = scene_->animations.at(static_cast<std::size_t>(selection_.index));
        return {animation.start(), animation.end()};
    }
    double start = std::numeric_limits<double>::max(), end = std::numeric_limits<double>::lowest();
    for (const auto& animation : scene_->animations) {
        start = std::min(start, animation.start());
        end = std::max(end, animation.end());
    }
    return {start, end};
}

void AnimationPlayer::select(const scene::AnimationSelection& selection) {
    selection_ = selection;
    stepOrigin_ = time_;
    steps_ = 0;
    posed_ = true;
    poseDue_ = true;
}

void AnimationPlayer::setTime(double seconds) {
    playing_ = false;
    time_ = seconds;
    posed_ = true;
    poseDue_ = true;
}

void AnimationPlayer::play() {
    if (!hasAnimations()) return;
    playing_ = true;
    stepOrigin_ = time_;
    steps_ = 0;
    posed_ = true;
    poseDue_ = true;
}

void AnimationPlayer::pause() {
    playing_ = false;
}

void AnimationPlayer::setSpeed(double factor) {
    speed_ = factor;
    // A scripted run's frames count from here at the new speed.
    stepOrigin_ = time_;
    steps_ = 0;
}

void AnimationPlayer::advance(double seconds) {
    if (playing_) moveTo(time_ + seconds * speed_);
}

void AnimationPlayer::step() {
    if (!playing_) return;
    ++steps_;
    moveTo(stepOrigin_ + static_cast<double>(steps_) * speed_ / SCRIPTED_FPS);
}

// Past the end the playhead comes back to the start (a loop, as glTF viewers play); a span of length 0
// (one key) stays at its start.
void AnimationPlayer::moveTo(double seconds) {
    const auto [start, end] = span();
    const double length = end - start;
    if (!(length > 0.0))
        seconds = start;
    else if (seconds < start || seconds > end)
        seconds = start + (seconds - start - length * std::floor((seconds - start) / length));
    time_ = seconds;
    posed_ = true;
    poseDue_ = true;
}

void AnimationPlayer::setWeights(int node, std::vector<double> weights) {
    if (!scene_ || node < 0 || node >= static_cast<int>(scene_->nodes.size())) return;
    scene_->nodes[static_cast<std::size_t>(node)].weights = weights;
    weightEdits_[node] = std::move(weights);
    weightsDue_ = true;
}

bool AnimationPlayer::animatesWeights(int node) const {
    for (std::size_t a = 0; a < scene_->animations.size(); ++a) {
        if (!selection_.all && static_cast<int>(a) != selection_.index) continue;
        for (const auto& channel : scene_->animations[a].channels)
            if (channel.node == node && channel.path == scene::AnimationPath::Weights) return true;
    }
    return false;
}

// The rest nodes, the hand-set weights over them, then the selected animations at the time: an edit
// of weights the animation writes is dropped, the animation's value stands from now on.
void AnimationPlayer::pose() {
    scene_->nodes = rest_;
    for (const auto& [node, weights] : weightEdits_)
        scene_->nodes[static_cast<std::size_t>(node)].weights = weights;
    scene::applyAnimations(*scene_, selection_, time_);
    std::erase_if(weightEdits_, [this](const auto& edit) { return animatesWeights(edit.first); });
}

bool AnimationPlayer::update() {
    if (!scene_) return false;
    const bool changed = poseDue_ || weightsDue_;
    if (poseDue_) pose(); // the edited weights are written into the nodes already (setWeights)
    poseDue_ = weightsDue_ = false;
    return changed;
}

} // namespace nacre::view
