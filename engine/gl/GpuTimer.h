#pragma once
// GPU time of a pass, from GL_TIME_ELAPSED queries (ARB_timer_query, core since 3.3). Results are
// read after the frame, when they are available, so measuring never stalls the pass it measures.

#include "gl/Objects.h"

#include <string>
#include <vector>

namespace nacre::gl {

class GpuTimer {
  public:
    // Starts timing the named pass; ends the pass before it, if any (passes do not nest).
    void begin(const std::string& pass);
    void end();
    // Waits for the results; returns (pass, milliseconds) in the order begun, and resets.
    std::vector<std::pair<std::string, double>> collect();

  private:
    struct Entry {
        std::string pass;
        Query query;
    };
    std::vector<Entry> entries_;
    std::vector<Query> spare_;
    bool open_ = false;
};

} // namespace nacre::gl
