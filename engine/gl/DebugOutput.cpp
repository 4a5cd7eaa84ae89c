#include "gl/DebugOutput.h"

#include "gl/GL.h"

#include <cstdio>
#include <sstream>

namespace nacre::gl {

bool DebugMessage::isError() const {
    return type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH;
}

std::string DebugMessage::describe() const {
    const char* severityName = severity == GL_DEBUG_SEVERITY_HIGH     ? "high"
                               : severity == GL_DEBUG_SEVERITY_MEDIUM ? "medium"
                               : severity == GL_DEBUG_SEVERITY_LOW    ? "low"
                                                                      : "notification";
    const char* typeName = type == GL_DEBUG_TYPE_ERROR                 ? "error"
                           : type == GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR ? "deprecated"
                           : type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR  ? "undefined behavior"
                           : type == GL_DEBUG_TYPE_PERFORMANCE         ? "performance"
                           : type == GL_DEBUG_TYPE_PORTABILITY         ? "portability"
                                                                       : "other";
    std::ostringstream out;
    out << "GL " << typeName << " (" << severityName << ", id " << id << "): " << text;
    return out.str();
}

DebugOutput::DebugOutput(bool printToStderr) : print_(printToStderr) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(&DebugOutput::callback, this);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

DebugOutput::~DebugOutput() {
    glDebugMessageCallback(nullptr, nullptr);
    glDisable(GL_DEBUG_OUTPUT);
}

void DebugOutput::callback(unsigned source, unsigned type, unsigned id, unsigned severity, int length,
                           const char* message, const void* user) {
    auto* self = static_cast<DebugOutput*>(const_cast<void*>(user));
    DebugMessage entry{source, type, id, severity,
                       length >= 0 ? std::string(message, static_cast<std::size_t>(length))
                                   : std::string(message)};
    // Notifications (buffer placement hints and the like) are kept but never printed.
    if (self->print_ && severity != GL_DEBUG_SEVERITY_NOTIFICATION)
        std::fprintf(stderr, "nacre: %s\n", entry.describe().c_str());
    self->messages_.push_back(std::move(entry));
}

std::size_t DebugOutput::errorCount() const {
    std::size_t count = 0;
    for (const auto& message : messages_) count += message.isError() ? 1 : 0;
    return count;
}

std::vector<std::string> DebugOutput::takeErrors() {
    std::vector<std::string> errors;
    for (; reported_ < messages_.size(); ++reported_)
        if (messages_[reported_].isError()) errors.push_back(messages_[reported_].describe());
    for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
        std::ostringstream text;
        text << "glGetError: 0x" << std::hex << error;
        errors.push_back(text.str());
    }
    return errors;
}

} // namespace nacre::gl
