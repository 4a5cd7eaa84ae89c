#include "view/Script.h"

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace nacre::view {
namespace {
// The whole text as a finite number, or nothing.
std::optional<double> parseNumber(const std::string& text) {
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used != text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}
} // namespace

double ScriptEvent::number(std::size_t index) const {
    const std::string& text = arguments.at(index);
    const std::optional<double> value = parseNumber(text);
    if (!value)
        throw ScriptError("line " + std::to_string(line) + ": " + verb + ": expected a number, got '" + text +
                          "'");
    return *value;
}

std::vector<ScriptEvent> readScript(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw ScriptError(file.string() + ": cannot be read");
    // verb -> (least, most) arguments
    static const std::map<std::string, std::pair<std::size_t, std::size_t>> ARITY = {
        {"orbit", {2, 2}},  {"pan", {2, 2}},          {"zoom", {1, 1}},      {"key", {1, 1}},
        {"view", {1, 1}},   {"exposure", {1, 1}},     {"tonemap", {1, 1}},   {"camera", {1, 1}},
        {"cursor", {2, 2}}, {"light", {3, 5}},        {"fly", {3, 3}},       {"frame", {0, 0}},
        {"drop", {1, 16}},  {"wait-shaders", {1, 1}}, {"bvh-depth", {1, 1}}, {"animation", {1, 16}},
        {"time", {1, 1}},   {"play", {0, 0}},         {"pause", {0, 0}},     {"speed", {1, 1}},
        {"weight", {3, 3}}, {"variant", {1, 1}}};
    // Verbs whose every argument is a number: checked here, so that a typo fails before the window opens.
    static const std::set<std::string> NUMERIC = {"orbit",  "pan",    "zoom",      "exposure",
                                                  "camera", "cursor", "fly",       "time",
                                                  "speed",  "weight", "bvh-depth", "wait-shaders"};
    std::vector<ScriptEvent> events;
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        const auto fail = [&](const std::string& what) {
            throw ScriptError(file.string() + ":" + std::to_string(line) + ": " + what);
        };
        if (const auto hash = text.find('#'); hash != std::string::npos) text.resize(hash);
        std::istringstream words(text);
        ScriptEvent event;
        event.line = line;
        if (!(words >> event.verb)) continue;
        for (std::string word; words >> word;) event.arguments.push_back(word);
        const auto arity = ARITY.find(event.verb);
        if (arity == ARITY.end()) fail("unknown event '" + event.verb + "'");
        const auto [least, most] = arity->second;
        if (event.arguments.size() < least || event.arguments.size() > most)
            fail(event.verb + " takes " +
                 (least == most ? std::to_string(least)
                                : std::to_string(least) + " to " + std::to_string(most)) +
                 " argument(s)");
        if (NUMERIC.contains(event.verb))
            for (const auto& argument : event.arguments)
                if (!parseNumber(argument)) fail(event.verb + ": expected a number, got '" + argument + "'");
        if (event.verb == "speed" && !(*parseNumber(event.arguments[0]) > 0.0))
            fail("speed: must be > 0, got '" + event.arguments[0] + "'");
        events.push_back(std::move(event));
    }
    return events;
}

} // namespace nacre::view
