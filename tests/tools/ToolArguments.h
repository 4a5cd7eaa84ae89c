#pragma once
// Argument helpers shared by the image tools. Errors are UsageError, which the mains turn into exit 2.

#include <stdexcept>
#include <string>
#include <vector>

namespace nacre::tools {

class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Cursor over argv[1..]: options with values consume the following argument.
class ToolArguments {
  public:
    ToolArguments(int argc, char** argv);
    bool done() const { return next_ >= arguments_.size(); }
    std::string take();
    // The value after option `name`, parsed as a finite float.
    float takeFloat(const std::string& name);
    std::string takeValue(const std::string& name);

  private:
    std::vector<std::string> arguments_;
    std::size_t next_ = 0;
};

} // namespace nacre::tools
