#include "platform/Profiler.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cstring>

namespace svogi::platform {

namespace {
double nowMs() {
    using namespace std::chrono;
    return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Profiler::Profiler(bool useTimerQueries, std::size_t historyLength)
    : useQueries_(useTimerQueries), historyLength_(historyLength) {}

Profiler::Scope::Scope(Profiler& p, const char* name) : p_(p) {
    p_.begin(name);
}
Profiler::Scope::~Scope() {
    p_.end();
}

void Profiler::beginFrame() {
    pending_.clear();
    queriesUsed_ = 0;
}

void Profiler::begin(const char* name) {
    assert(!open_ && "profiler scopes do not nest");
    open_ = true;
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(std::strlen(name)), name);
    Pending p;
    p.name = name;
    if (useQueries_) {
        if (queriesUsed_ == queryPool_.size()) {
            GLuint q = 0;
            glCreateQueries(GL_TIME_ELAPSED, 1, &q);
            queryPool_.emplace_back(q);
        }
        p.query = queryPool_[queriesUsed_++].id();
        glBeginQuery(GL_TIME_ELAPSED, p.query);
    } else {
        glFinish();
        p.cpuStart = nowMs();
    }
    pending_.push_back(std::move(p));
}

void Profiler::end() {
    assert(open_);
    open_ = false;
    Pending& p = pending_.back();
    if (useQueries_) {
        glEndQuery(GL_TIME_ELAPSED);
    } else {
        glFinish();
        p.ms = nowMs() - p.cpuStart;
    }
    glPopDebugGroup();
}

void Profiler::endFrame() {
    // Scopes that ran more than once in a frame (a rebuild after growing a buffer) add up.
    last_.clear();
    for (auto& p : pending_) {
        if (useQueries_) {
            GLuint64 ns = 0;
            glGetQueryObjectui64v(p.query, GL_QUERY_RESULT, &ns);
            p.ms = static_cast<double>(ns) * 1e-6;
        }
        auto it = std::find_if(last_.begin(), last_.end(), [&](auto& e) { return e.first == p.name; });
        if (it == last_.end())
            last_.emplace_back(p.name, p.ms);
        else
            it->second += p.ms;
    }
    for (const auto& [name, ms] : last_) {
        auto& h = history_[name];
        h.push_back(ms);
        while (h.size() > historyLength_) h.pop_front();
    }
    pending_.clear();
}

TimingStats Profiler::stats(const std::string& name) const {
    TimingStats s;
    auto it = history_.find(name);
    if (it == history_.end() || it->second.empty()) return s;
    std::vector<double> v(it->second.begin(), it->second.end());
    s.last = v.back();
    std::sort(v.begin(), v.end());
    s.min = v.front();
    s.max = v.back();
    s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    return s;
}

std::vector<std::string> Profiler::names() const {
    std::vector<std::string> n;
    for (const auto& [name, ms] : last_) n.push_back(name);
    return n;
}

}  // namespace svogi::platform
