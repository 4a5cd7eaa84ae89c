#include "ToolArguments.h"

#include <cmath>

namespace nacre::tools {

ToolArguments::ToolArguments(int argc, char** argv) : arguments_(argv + (argc > 0 ? 1 : 0), argv + argc) {}

std::string ToolArguments::take() {
    if (done()) throw UsageError("missing argument");
    return arguments_[next_++];
}

std::string ToolArguments::takeValue(const std::string& name) {
    if (done()) throw UsageError(name + " needs a value");
    return take();
}

float ToolArguments::takeFloat(const std::string& name) {
    const std::string text = takeValue(name);
    std::size_t consumed = 0;
    float value = 0.0f;
    try {
        value = std::stof(text, &consumed);
    } catch (const std::exception&) {
        throw UsageError(name + ": '" + text + "' is not a number");
    }
    if (consumed != text.size() || !std::isfinite(value)) {
        throw UsageError(name + ": '" + text + "' is not a finite number");
    }
    return value;
}

} // namespace nacre::tools
