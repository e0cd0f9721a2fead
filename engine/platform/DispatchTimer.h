#pragma once
// Where a stage's time goes, program by program: the time of each dispatch (or draw) of one build, summed per
// program (`svogi bench --dispatch-times`). Off unless asked for: a timed dispatch waits for the GPU before
// and after itself (glFinish + wall clock, on every device), which serializes the work, so the bench runs it
// on frames of its own after the timed ones.
#include <epoxy/gl.h>

#include <chrono>
#include <map>
#include <string>
#include <utility>

namespace svogi::platform {

class DispatchTimer {
  public:
    struct Entry {
        double ms = 0.0;
        int calls = 0;
    };

    bool enabled = false;

    // Runs `dispatch` (the GL calls of one dispatch or draw); timed under `program` when enabled.
    template <class Dispatch>
    void run(const std::string& program, Dispatch&& dispatch) {
        if (!enabled) {
            dispatch();
            return;
        }
        glFinish();
        const auto start = std::chrono::steady_clock::now();
        dispatch();
        glFinish();
        Entry& e = current_[program];
        e.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        ++e.calls;
    }

    void begin() { current_.clear(); }           // an attempt at a build starts
    void end() { last_ = std::move(current_); }  // it succeeded: its times become last()
    const std::map<std::string, Entry>& last() const { return last_; }  // per program, the last build
    // The last build's times, once: empty when no build finished since the last call (a frozen tree).
    std::map<std::string, Entry> takeLast() { return std::exchange(last_, {}); }

  private:
    std::map<std::string, Entry> current_, last_;
};

}  // namespace svogi::platform
