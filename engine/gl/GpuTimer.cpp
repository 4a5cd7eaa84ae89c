#include "gl/GpuTimer.h"

namespace nacre::gl {

void GpuTimer::begin(const std::string& pass) {
    if (open_) end();
    Query query;
    if (!spare_.empty()) {
        query = std::move(spare_.back());
        spare_.pop_back();
    } else {
        query = Query::create(GL_TIME_ELAPSED);
    }
    glBeginQuery(GL_TIME_ELAPSED, query.name());
    entries_.push_back({pass, std::move(query)});
    open_ = true;
}

void GpuTimer::end() {
    if (!open_) return;
    glEndQuery(GL_TIME_ELAPSED);
    open_ = false;
}

std::vector<std::pair<std::string, double>> GpuTimer::collect() {
    end();
    std::vector<std::pair<std::string, double>> results;
    for (auto& entry : entries_) {
        GLuint64 nanoseconds = 0;
        glGetQueryObjectui64v(entry.query.name(), GL_QUERY_RESULT, &nanoseconds);
        results.emplace_back(entry.pass, static_cast<double>(nanoseconds) * 1e-6);
        spare_.push_back(std::move(entry.query));
    }
    entries_.clear();
    return results;
}

} // namespace nacre::gl
