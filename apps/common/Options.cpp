#include "common/Options.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace nacre::app {
namespace {

int parseInt(const std::string& option, const std::string& text, int minimum) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < minimum)
        throw UsageError(option + ": expected an integer >= " + std::to_string(minimum) + ", got '" + text +
                         "'");
    return value;
}

std::uint64_t parseCount(const std::string& option, const std::string& text) {
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value == 0)
        throw UsageError(option + ": expected a whole number >= 1, got '" + text + "'");
    return value;
}

double parseDouble(const std::string& option, const std::string& text) {
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value))
        throw UsageError(option + ": expected a finite number, got '" + text + "'");
    return value;
}

// A number that must also fit a float (a double beyond the float range would become infinite).
float parseFloat(const std::string& option, const std::string& text) {
    const double value = parseDouble(option, text);
    if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max()))
        throw UsageError(option + ": expected a finite number, got '" + text + "'");
    return static_cast<float>(value);
}

// The largest sequence nacre-shot writes (a typo such as --fps 30000 should not fill the disk).
constexpr std::size_t MAX_SEQUENCE_FRAMES = 1000000;

} // namespace

std::vector<double> sequenceTimes(double start, double end, double fps) {
    std::vector<double> times;
    const double frames = (end - start) * fps;
    const auto last = static_cast<std::size_t>(std::floor(frames + 1e-6));
    for (std::size_t i = 0; i <= last; ++i) times.push_back(start + static_cast<double>(i) / fps);
    return times;
}

std::filesystem::path sequenceFrameName(const std::filesystem::path& pattern, std::size_t number) {
    const std::string name = pattern.filename().string();
    const auto first = name.find('#');
    if (first == std::string::npos) return pattern;
    const auto end = name.find_first_not_of('#', first);
    const std::size_t width = (end == std::string::npos ? name.size() : end) - first;
    std::string digits = std::to_string(number);
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    return pattern.parent_path() / (name.substr(0, first) + digits + name.substr(first + width));
}

std::string shotUsage() {
    return "usage: nacre-shot SCENE -o OUT.png|OUT.exr [options]\n"
           "  --size WxH              image size (default 1280x720)\n"
           "  --scene N               glTF scene (default: the file's default scene)\n"
           "  --camera N              glTF camera (default: the first; none: a camera framing the scene)\n"
           "  --backend egl|osmesa    headless GL context (default: EGL, then OSMesa)\n"
           "  --exposure EV           exposure in stops (PNG only, default 0)\n"
           "  --tonemap neutral|aces|none   display transform (PNG only, default neutral: Khronos PBR "
           "Neutral)\n"
           "  --aov NAME              write a G-buffer channel (EXR): position normal albedo roughness\n"
           "                          metallic depth emissive clearcoat clearcoat-normal sheen\n"
           "                          sheen-roughness anisotropy anisotropy-direction iridescence\n"
           "                          node material (glTF indices, background -1)\n"
           "                          light-count (lights evaluated per pixel)\n"
           "  --forward               render forward (one pass, every light at every fragment) instead of\n"
           "                          deferred; not with --aov\n"
           "  --light-culling auto|tiled|none|volumes   light culling of the deferred path (default auto:\n"
           "                          tiled from 8 point or spot lights; volumes: stenciled light volumes)\n"
           "  --json                  print frame statistics as one JSON object on stdout\n"
           "  --repeat N              render N measured frames after one warm-up (timings: median/min/max)\n"
           "  --samples N             anti-aliasing: N sub-pixel-jittered frames averaged into each image,\n"
           "                          1 to 256 (default 8 for PNG and radiance EXR, 1 for --aov; position,\n"
           "                          normal, depth, directions and ids never blend: the sample nearest\n"
           "                          the pixel's center)\n"
           "  --aa none|fxaa          post-process anti-aliasing of a one-sample PNG instead (default\n"
           "                          none; --samples then defaults to 1)\n"
           "  --specular-aa on|off    widen the roughness by the normals' variance within each pixel\n"
           "                          (default off: see docs/antialiasing.md; with on, the roughness\n"
           "                          AOV is the widened one)\n"
           "  --no-default-light      no directional light when the scene has none\n"
           "  --pick X,Y              print, as JSON, what lies under pixel (X, Y) (Y down from the top "
           "row);\n"
           "                          -o is then optional (no image without it); not with --json\n"
           "  --anisotropy N          anisotropic texture filtering, 1 (off, default) to 16\n"
           "  --max-triangles N       refuse a scene whose displacement makes more triangles (default "
           "20000000)\n"
           "  --max-image-pixels N    refuse a texture of more pixels (default 67108864, 8192^2)\n"
           "  --max-total-image-pixels N  refuse images of more pixels in all (default 100000000)\n"
           "  --max-buffer-bytes N    refuse buffers declaring more bytes in all (default 1073741824)\n"
           "  --max-node-depth N      refuse a node hierarchy deeper than N levels (default 1024)\n"
           "  --max-accessor-bytes N  refuse accessors decoding to more bytes in all, a shared one counted\n"
           "                          at each use (default 536870912)\n"
           "  --max-gpu-bytes N       refuse a scene whose upload would take more GPU memory (default\n"
           "                          805306368, estimated before the upload)\n"
           "  --env FILE              equirectangular HDR environment (.hdr, .exr), +Y up\n"
           "  --env-intensity X       environment radiance scale (default 1)\n"
           "  --env-rotation DEG      environment rotation about +Y (default 0)\n"
           "  --env-background blur|sharp|none   what shows behind the scene (default blur)\n"
           "  --sh-order L            SH order of the diffuse environment light, 0 to 8 (default 2)\n"
           "  --sh-window none|hann|lanczos      SH window (default: one only where it removes negative "
           "irradiance)\n"
           "  --time T                the animations' pose at T seconds (default: the rest pose)\n"
           "  --animation N|NAME|all  which animation plays (default all)\n"
           "  --variant NAME|N        the KHR_materials_variants variant drawn (default: the file's\n"
           "                          default materials; --json lists the variants)\n"
           "  --time-range START:END  a sequence: one image per frame from START to END seconds, both\n"
           "                          included; -o names the frames with a run of # (frame_####.png)\n"
           "  --fps F                 the sequence's frames per second (default 30)\n"
           "  --orbit DEGREES         turn the default camera about the scene's up axis (+Y) by DEGREES;\n"
           "                          in a sequence, frame i of N by DEGREES * i / N (a turntable)\n"
           "exit status: 0 ok, 1 internal error, 2 bad input or command line, 3 no GL context\n";
}

int shotSamples(const ShotOptions& options) {
    if (options.samples) return *options.samples;
    return options.aov || options.postAa != render::PostAa::None ? 1 : DEFAULT_SHOT_SAMPLES;
}

render::FrameSettings frameSettingsFrom(const ShotOptions& options) {
    render::FrameSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.exposureEv = options.exposureEv;
    settings.tonemap = options.tonemap;
    settings.postAa = options.postAa;
    settings.path = options.path;
    settings.lightCulling = options.lightCulling;
    settings.specularAa = options.specularAa;
    return settings;
}

ShotOptions parseShotOptions(const std::vector<std::string>& arguments) {
    ShotOptions options;
    std::vector<std::string> positional;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        auto value = [&]() -> const std::string& {
            if (i + 1 >= arguments.size()) throw UsageError(argument + ": missing value");
            return arguments[++i];
        };
        if (argument == "-h" || argument == "--help") {
            options.help = true;
        } else if (argument == "-o" || argument == "--output") {
            options.output = value();
        } else if (argument == "--size") {
            const std::string& size = value();
            const auto x = size.find('x');
            if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + size + "'");
            // 16384 is the largest texture size GL 4.5 implementations commonly offer.
            constexpr int MAX_IMAGE_SIZE = 16384;
            options.width = parseInt("--size", size.substr(0, x), 1);
            options.height = parseInt("--size", size.substr(x + 1), 1);
            if (options.width > MAX_IMAGE_SIZE || options.height > MAX_IMAGE_SIZE)
                throw UsageError("--size: at most " + std::to_string(MAX_IMAGE_SIZE) + " pixels a side");
        } else if (argument == "--scene") {
            options.sceneIndex = parseInt(argument, value(), 0);
        } else if (argument == "--camera") {
            options.cameraIndex = parseInt(argument, value(), 0);
        } else if (argument == "--backend") {
            const std::string& name = value();
            if (name != "egl" && name != "osmesa")
                throw UsageError("--backend: expected egl or osmesa, got '" + name + "'");
            options.backend = gl::parseBackend(name);
        } else if (argument == "--exposure") {
            options.exposureEv = parseFloat(argument, value());
        } else if (argument == "--tonemap") {
            const std::string& name = value();
            const auto tonemap = render::parseTonemap(name);
            if (!tonemap) throw UsageError("--tonemap: expected neutral, aces or none, got '" + name + "'");
            options.tonemap = *tonemap;
        } else if (argument == "--aov") {
            const std::string& name = value();
            options.aov = render::parseAov(name);
            if (!options.aov)
                throw UsageError("--aov: expected position, normal, albedo, roughness, metallic, depth, "
                                 "emissive, clearcoat, clearcoat-normal, sheen, sheen-roughness, anisotropy, "
                                 "anisotropy-direction, iridescence or light-count, got '" +
                                 name + "'");
        } else if (argument == "--forward") {
            options.path = render::RenderPath::Forward;
        } else if (argument == "--light-culling") {
            const std::string& name = value();
            const auto culling = render::parseLightCulling(name);
            if (!culling)
                throw UsageError("--light-culling: expected auto, tiled, none or volumes, got '" + name +
                                 "'");
            options.lightCulling = *culling;
        } else if (argument == "--json") {
            options.json = true;
        } else if (argument == "--repeat") {
            options.repeat = parseInt(argument, value(), 1);
        } else if (argument == "--aa") {
            const std::string& name = value();
            const auto postAa = render::parsePostAa(name);
            if (!postAa) throw UsageError("--aa: expected none or fxaa, got '" + name + "'");
            options.postAa = *postAa;
        } else if (argument == "--specular-aa") {
            const std::string& state = value();
            if (state != "on" && state != "off")
                throw UsageError("--specular-aa: expected on or off, got '" + state + "'");
            options.specularAa = state == "on";
        } else if (argument == "--samples") {
            options.samples = parseInt(argument, value(), 1);
            if (*options.samples > MAX_SHOT_SAMPLES)
                throw UsageError("--samples: at most " + std::to_string(MAX_SHOT_SAMPLES));
        } else if (argument == "--anisotropy") {
            options.anisotropy = static_cast<float>(parseInt(argument, value(), 1));
            if (options.anisotropy > 16.0f) throw UsageError("--anisotropy: at most 16");
        } else if (argument == "--max-triangles") {
            options.maxTriangles = static_cast<std::uint64_t>(parseInt(argument, value(), 1));
        } else if (argument == "--max-image-pixels") {
            options.limits.maxImagePixels = parseCount(argument, value());
        } else if (argument == "--max-total-image-pixels") {
            options.limits.maxTotalImagePixels = parseCount(argument, value());
        } else if (argument == "--max-buffer-bytes") {
            options.limits.maxBufferBytes = parseCount(argument, value());
        } else if (argument == "--max-accessor-bytes") {
            options.limits.maxAccessorBytes = parseCount(argument, value());
        } else if (argument == "--max-node-depth") {
            options.limits.maxNodeDepth = parseInt(argument, value(), 1);
        } else if (argument == "--max-gpu-bytes") {
            options.maxGpuBytes = parseCount(argument, value());
        } else if (argument == "--env") {
            options.environment = value();
        } else if (argument == "--env-intensity") {
            options.environmentSettings.intensity = parseFloat(argument, value());
            if (options.environmentSettings.intensity < 0.0f)
                throw UsageError("--env-intensity: must be >= 0");
        } else if (argument == "--env-rotation") {
            options.environmentSettings.rotationDegrees = parseFloat(argument, value());
        } else if (argument == "--env-background") {
            const std::string& name = value();
            const auto background = render::parseEnvironmentBackground(name);
            if (!background)
                throw UsageError("--env-background: expected blur, sharp or none, got '" + name + "'");
            options.environmentSettings.background = *background;
        } else if (argument == "--sh-order") {
            options.environmentSettings.shOrder = parseInt(argument, value(), 0);
            if (options.environmentSettings.shOrder > 8) throw UsageError("--sh-order: at most 8");
        } else if (argument == "--sh-window") {
            const std::string& name = value();
            try {
                options.environmentSettings.window = shading::parseShWindow(name);
            } catch (const std::invalid_argument&) {
                throw UsageError("--sh-window: expected none, hann or lanczos, got '" + name + "'");
            }
        } else if (argument == "--pick") {
            const std::string& pixel = value();
            const auto comma = pixel.find(',');
            if (comma == std::string::npos) throw UsageError("--pick: expected X,Y, got '" + pixel + "'");
            options.pick = std::make_pair(parseInt("--pick", pixel.substr(0, comma), 0),
                                          parseInt("--pick", pixel.substr(comma + 1), 0));
        } else if (argument == "--time") {
            options.time = parseDouble(argument, value());
        } else if (argument == "--time-range") {
            const std::string& range = value();
            const auto colon = range.find(':');
            if (colon == std::string::npos)
                throw UsageError("--time-range: expected START:END, got '" + range + "'");
            options.timeRange = std::make_pair(parseDouble(argument, range.substr(0, colon)),
                                               parseDouble(argument, range.substr(colon + 1)));
            if (options.timeRange->second < options.timeRange->first)
                throw UsageError("--time-range: END must not be before START");
        } else if (argument == "--fps") {
            options.fps = parseDouble(argument, value());
            if (!(options.fps > 0.0)) throw UsageError("--fps: must be > 0");
        } else if (argument == "--variant") {
            options.variant = value();
        } else if (argument == "--animation") {
            options.animation = value();
        } else if (argument == "--orbit") {
            options.orbitDegrees = parseDouble(argument, value());
        } else if (argument == "--no-default-light") {
            options.defaultLight = false;
        } else if (!argument.empty() && argument[0] == '-') {
            throw UsageError("unknown option '" + argument + "'");
        } else {
            positional.push_back(argument);
        }
    }
    if (options.help) return options;
    if (positional.size() != 1)
        throw UsageError(positional.empty() ? "no scene file given" : "more than one scene file given");
    options.scene = positional[0];
    if (options.pick) {
        if (options.pick->first >= options.width || options.pick->second >= options.height)
            throw UsageError("--pick: pixel " + std::to_string(options.pick->first) + "," +
                             std::to_string(options.pick->second) + " is outside the " +
                             std::to_string(options.width) + "x" + std::to_string(options.height) + " image");
        if (options.json) throw UsageError("--pick prints its own JSON object: leave out --json");
        if (options.output.empty()) return options; // nothing to render
    }
    if (options.output.empty()) throw UsageError("no output file given (-o OUT.png or OUT.exr)");
    const std::string extension = options.output.extension().string();
    if (extension != ".png" && extension != ".exr")
        throw UsageError("-o: the output must end in .png or .exr, got '" + options.output.string() + "'");
    if (options.aov && extension != ".exr")
        throw UsageError("--aov writes linear floats: the output must be .exr");
    if (options.time && options.timeRange)
        throw UsageError("--time renders one pose, --time-range a sequence: leave out one of them");
    if (options.animation != "all" && !options.time && !options.timeRange)
        throw UsageError("--animation chooses what plays at --time or over --time-range: give one of them");
    if (options.orbitDegrees && options.cameraIndex)
        throw UsageError("--orbit turns the default camera: leave out --camera");
    if (options.timeRange) {
        if (options.output.filename().string().find('#') == std::string::npos)
            throw UsageError("--time-range writes one image per frame: -o must name them with a run of # "
                             "(frame_####.png)");
        const double frames = (options.timeRange->second - options.timeRange->first) * options.fps;
        if (frames + 1.0 > static_cast<double>(MAX_SEQUENCE_FRAMES))
            throw UsageError("--time-range at --fps makes more than " + std::to_string(MAX_SEQUENCE_FRAMES) +
                             " frames");
        if (options.pick) throw UsageError("--pick looks at one frame: leave out --time-range");
        if (options.repeat > 0) throw UsageError("--repeat times one frame: leave out --time-range");
    }
    if (options.postAa != render::PostAa::None) {
        if (options.samples && *options.samples > 1)
            throw UsageError("--aa filters a one-sample image: leave out --samples (or give 1)");
        if (options.aov || options.output.extension() == ".exr")
            throw UsageError("--aa filters the display image: PNG output only (not --aov or .exr)");
    }
    if (options.path == render::RenderPath::Forward && options.aov)
        throw UsageError("--aov reads the G-buffer, which --forward does not write: leave out one of them");
    return options;
}

} // namespace nacre::app
