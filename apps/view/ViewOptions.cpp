#include "view/ViewOptions.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace nacre::view {

std::string viewUsage() {
    return "usage: nacre-view [SCENE] [options]   (no SCENE: an empty window; drop a glTF on it)\n"
           "  nacre-shot's options apply: --size WxH (window size), --scene N, --camera N, --exposure EV,\n"
           "  --tonemap neutral|aces|none, --aa none|fxaa, --aov NAME (first view), --no-default-light,\n"
           "  --anisotropy N,\n"
           "  --max-triangles N, --env FILE, --env-intensity X, --env-rotation DEG, --env-background B,\n"
           "  --sh-order L, --sh-window W (see nacre-shot --help); not -o, --json, --repeat, --pick, "
           "--backend,\n"
           "  --time-range, --fps, --orbit\n"
           "  --time T                start paused at the pose at T seconds (as nacre-shot --time)\n"
           "  --animation N|NAME|all  which animation plays (default all); without --time it plays from its\n"
           "                          start in the window, and scripted mode starts at the rest pose\n"
           "  --frames N              scripted mode: render N frames, save --screenshot, exit\n"
           "  --screenshot FILE.png   with --frames: the window's last frame as PNG (FILE.exr beside it: "
           "radiance)\n"
           "  --script FILE           with --frames: input events played first (docs/viewer.md)\n"
           "  --no-vsync              swap without waiting for the vertical blank\n"
           "  --no-panel              no Dear ImGui panel\n"
           "  --hidden                no visible window (scripted mode)\n"
           "  --print-pick            with --frames: print what is under the cursor (script 'cursor X Y') on "
           "stdout\n"
           "  --quit-after S          interactive mode: close the window after S seconds (tests of the idle "
           "loop)\n"
           "fly mode (G): W/S forward and back, A/D sideways, E/Q up and down, left drag looks\n"
           "keys: F frame the scene, R reset the camera, C next glTF camera, 1-9 views (final, position,\n"
           "  normal, albedo, roughness, metallic, depth, emissive, light-count), B culling overlay (BVH "
           "and\n"
           "  object boxes), L freeze the culling camera, P screenshot, H panel, Esc quit;\n"
           "  left drag orbit, middle drag or shift+left drag pan, wheel zoom; drop a glTF on the window\n"
           "exit status: 0 ok, 1 internal error, 2 bad input or command line, 3 no window or GL context\n";
}

ViewOptions parseViewOptions(const std::vector<std::string>& arguments) {
    ViewOptions options;
    std::vector<std::string> shotArguments;
    std::string animation = "all";
    render::PostAa postAa = render::PostAa::None;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= arguments.size()) throw app::UsageError(argument + ": missing value");
            return arguments[++i];
        };
        if (argument == "-h" || argument == "--help") {
            options.help = true;
        } else if (argument == "--frames") {
            const std::string& text = value();
            int frames = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), frames);
            if (error != std::errc() || end != text.data() + text.size() || frames < 1)
                throw app::UsageError("--frames: expected an integer >= 1, got '" + text + "'");
            options.frames = frames;
        } else if (argument == "--screenshot") {
            options.screenshot = value();
            if (options.screenshot.extension() != ".png")
                throw app::UsageError(
                    "--screenshot: the file must end in .png (the .exr is written beside it)");
        } else if (argument == "--script") {
            options.script = value();
        } else if (argument == "--no-vsync") {
            options.vsync = false;
        } else if (argument == "--no-panel") {
            options.panel = false;
        } else if (argument == "--hidden") {
            options.hidden = true;
        } else if (argument == "--print-pick") {
            options.printPick = true;
        } else if (argument == "--quit-after") {
            const std::string& text = value();
            char* end = nullptr;
            const double seconds = std::strtod(text.c_str(), &end);
            if (end != text.c_str() + text.size() || !(seconds > 0.0) || !std::isfinite(seconds))
                throw app::UsageError("--quit-after: expected a number of seconds > 0, got '" + text + "'");
            options.quitAfter = seconds;
        } else if (argument == "--aa") {
            // Taken here: nacre-shot's parser allows it with a PNG only, and the viewer's -o is an .exr.
            const std::string& name = value();
            const auto parsed = render::parsePostAa(name);
            if (!parsed) throw app::UsageError("--aa: expected none or fxaa, got '" + name + "'");
            postAa = *parsed;
        } else if (argument == "--animation") {
            // Taken here: nacre-shot's parser wants --time with it, the viewer plays it without.
            animation = value();
        } else if (argument == "-o" || argument == "--output" || argument == "--json" ||
                   argument == "--repeat" || argument == "--pick" || argument == "--backend" ||
                   argument == "--time-range" || argument == "--fps" || argument == "--orbit") {
            throw app::UsageError(argument + ": a nacre-shot option that does not apply to the viewer");
        } else {
            shotArguments.push_back(argument);
        }
    }
    if (options.help) return options;
    if (options.frames == 0 && (!options.screenshot.empty() || !options.script.empty() || options.printPick))
        throw app::UsageError("--screenshot and --script belong to scripted mode: give --frames N");
    // nacre-shot's parser wants an output; the viewer's is the window (an .exr keeps --aov valid).
    shotArguments.insert(shotArguments.end(), {"-o", "nacre-view.exr"});
    try {
        options.shot = app::parseShotOptions(shotArguments);
    } catch (const app::UsageError& error) {
        if (std::string(error.what()) != "no scene file given") throw;
        // No scene: an empty window (a placeholder name satisfies nacre-shot's parser).
        shotArguments.push_back("nacre-view-no-scene.gltf");
        options.shot = app::parseShotOptions(shotArguments);
        options.shot.scene.clear();
        options.noScene = true;
    }
    options.shot.animation = animation;
    options.shot.postAa = postAa;
    return options;
}

} // namespace nacre::view
