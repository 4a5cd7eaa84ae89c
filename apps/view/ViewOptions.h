#pragma once
// nacre-view's command line: nacre-shot's options wherever they apply (parsed by the same
// app::parseShotOptions), and the viewer's own.

#include "common/Options.h"

#include <filesystem>
#include <string>
#include <vector>

namespace nacre::view {

struct ViewOptions {
    app::ShotOptions shot;            // scene, --size, --camera, --scene, --exposure, --tonemap, --env...
    int frames = 0;                   // --frames N: scripted mode, render N frames then exit (0: interactive)
    std::filesystem::path screenshot; // --screenshot FILE.png: written after the last scripted frame
    std::filesystem::path script;     // --script FILE: input events played before the frames
    bool vsync = true;                // --no-vsync
    bool panel = true;                // --no-panel
    bool hidden = false;              // --hidden: no visible window (scripted runs)
    bool printPick = false;           // --print-pick: with --frames, what is under the cursor on stdout
    double quitAfter =
        0.0;              // --quit-after S: the interactive loop closes the window after S seconds (0: never)
    bool noScene = false; // no SCENE: an empty window, waiting for a dropped glTF
    bool help = false;
};

// Throws app::UsageError.
ViewOptions parseViewOptions(const std::vector<std::string>& arguments);
std::string viewUsage();

} // namespace nacre::view
