#pragma once
// Per-pass timing. With trustworthy timer queries (real GPUs) each scope is a GL_TIME_ELAPSED query; on
// llvmpipe, whose queries are wrong (docs/platform.md), each scope is glFinish + a wall clock. Scopes do not
// nest: the frame is a flat chain of passes and stages. Each scope is also a KHR_debug group for GPU tools.
#include <epoxy/gl.h>

#include <deque>
#include <map>
#include <string>
#include <vector>

#include "gl/Objects.h"

namespace svogi::platform {

struct TimingStats {
    double last = 0.0, median = 0.0, min = 0.0, max = 0.0;
};

class Profiler {
  public:
    explicit Profiler(bool useTimerQueries, std::size_t historyLength = 120);

    class Scope {
      public:
        Scope(Profiler& p, const char* name);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

      private:
        Profiler& p_;
    };

    void beginFrame();
    void endFrame();  // resolves this frame's timings (waits for the GPU)

    // Milliseconds per scope name for the last completed frame, in the order the scopes ran.
    const std::vector<std::pair<std::string, double>>& lastFrame() const { return last_; }
    TimingStats stats(const std::string& name) const;
    std::vector<std::string> names() const;
    bool usesTimerQueries() const { return useQueries_; }
    void clearHistory() { history_.clear(); }

  private:
    void begin(const char* name);
    void end();

    struct Pending {
        std::string name;
        GLuint query = 0;
        double cpuStart = 0.0;
        double ms = 0.0;
    };
    bool useQueries_;
    std::size_t historyLength_;
    bool open_ = false;
    std::vector<gl::QueryName> queryPool_;
    std::size_t queriesUsed_ = 0;
    std::vector<Pending> pending_;
    std::vector<std::pair<std::string, double>> last_;
    std::map<std::string, std::deque<double>> history_;
};

}  // namespace svogi::platform
