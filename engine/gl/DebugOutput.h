#pragma once
// KHR_debug output: every message the driver sends is kept (and optionally printed), so that tests
// can fail on any GL error or high-severity message.

#include <cstddef>
#include <string>
#include <vector>

namespace nacre::gl {

struct DebugMessage {
    unsigned source = 0, type = 0, id = 0, severity = 0;
    std::string text;
    bool isError() const; // GL_DEBUG_TYPE_ERROR or GL_DEBUG_SEVERITY_HIGH
    std::string describe() const;
};

// Installs itself as the context's debug callback for its lifetime (synchronous output, so a
// message arrives inside the call that caused it).
class DebugOutput {
  public:
    explicit DebugOutput(bool printToStderr);
    ~DebugOutput();
    DebugOutput(const DebugOutput&) = delete;
    DebugOutput& operator=(const DebugOutput&) = delete;

    const std::vector<DebugMessage>& messages() const { return messages_; }
    std::size_t errorCount() const;
    // Also polls glGetError, which reports errors a driver may not send through KHR_debug.
    std::vector<std::string> takeErrors();

  private:
    static void callback(unsigned source, unsigned type, unsigned id, unsigned severity, int length,
                         const char* message, const void* user);
    std::vector<DebugMessage> messages_;
    std::size_t reported_ = 0;
    bool print_;
};

} // namespace nacre::gl
