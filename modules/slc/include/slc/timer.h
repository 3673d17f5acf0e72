// SLC pass timer: honest per-pass times on every driver.
//
// On llvmpipe GL_TIME_ELAPSED and GL_TIMESTAMP do not measure the work (measured: 1 ns for a compute
// dispatch, 19 ms for a draw that took 501 ms), because the software driver runs a command when it is
// flushed, not when it is timed. `Finish` therefore brackets each pass with glFinish and a steady clock;
// `Query` uses GL_TIMESTAMP queries, which are right on hardware drivers and cost no stall.
#pragma once

#include <slc/gl.h>

#include <chrono>
#include <string>
#include <vector>

namespace slc {

enum class TimingClock { Auto, Finish, Query };

// Auto picks Finish on software renderers (llvmpipe, softpipe, swrast, SwiftShader) and Query elsewhere.
TimingClock resolveTimingClock(TimingClock requested, const std::string& glRenderer);
bool isSoftwareRenderer(const std::string& glRenderer);
const char* toString(TimingClock clock);

struct PassTime {
    std::string name;
    double ms = 0.0;
};

class PassTimer {
public:
    explicit PassTimer(TimingClock clock = TimingClock::Finish);
    ~PassTimer();
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;

    TimingClock clock() const { return mClock; }
    void begin(const std::string& name);
    void end();
    // Resolves every pass timed since the last call, in the order they began.
    std::vector<PassTime> collect();

    // Times one pass for the lifetime of the scope, inside a debug group of the same name.
    class Scope {
    public:
        Scope(PassTimer& timer, const char* name) : mTimer(timer), mGroup(name) { mTimer.begin(name); }
        ~Scope() { mTimer.end(); }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        PassTimer& mTimer;
        gl::DebugGroup mGroup;
    };

private:
    struct Pending {
        std::string name;
        std::chrono::steady_clock::time_point start, stop;
        GLuint queries[2] = {0, 0};
    };
    TimingClock mClock;
    std::vector<Pending> mPending;
    std::vector<std::size_t> mOpen;
};

}  // namespace slc
