// SLC pass timer: honest per-pass times on every driver.
//
// On llvmpipe GL_TIME_ELAPSED and GL_TIMESTAMP do not measure the work (measured: 1 ns for a compute
// dispatch, 19 ms for a draw that took 501 ms), because the software driver runs a command when it is
// flushed, not when it is timed. `Finish` therefore brackets each pass with glFinish and a steady clock (a
// stall by design, right for software renderers and for benchmarks). `Query` uses GL_TIMESTAMP queries kept
// in a ring of frames in flight, read back only once the GPU has answered them (as Filament's
// FrameInfoManager does), so timing never stalls the pipeline: latest() is then a few frames old.
#pragma once

#include <slc/gl.h>

#include <chrono>
#include <deque>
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
    // Frames whose queries may be pending at once; a frame beyond that waits for the oldest (a stall only
    // when the GPU is that far behind).
    static constexpr std::size_t kFramesInFlight = 4;

    explicit PassTimer(TimingClock clock = TimingClock::Finish);
    ~PassTimer();
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;

    TimingClock clock() const { return mClock; }
    // Passes are timed between beginFrame and endFrame; they may nest.
    void beginFrame();
    void begin(const std::string& name);
    void end();
    void endFrame();
    // The passes of the newest resolved frame, in the order they began: with Finish the frame just ended;
    // with Query the newest frame whose queries have all completed, never waiting (empty before the first).
    const std::vector<PassTime>& latest() const { return mLatest; }
    // Waits for every frame in flight, so latest() is the frame just ended (a stall: for final reports).
    void waitForAll();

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
    using Frame = std::vector<Pending>;
    bool ready(const Frame& frame) const;
    std::vector<PassTime> resolve(Frame& frame);  // reads (waiting if need be) and recycles its queries
    GLuint query();

    TimingClock mClock;
    Frame mCurrent;
    std::vector<std::size_t> mOpen;
    std::deque<Frame> mInFlight;
    std::vector<GLuint> mFreeQueries;
    std::vector<PassTime> mLatest;
};

}  // namespace slc
