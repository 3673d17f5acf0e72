// glkit pass timer: honest per-pass times on every driver (compiled per user, like gl.h).
//
// On llvmpipe GL_TIME_ELAPSED and GL_TIMESTAMP do not measure the work (measured: 1 ns for a compute
// dispatch, 19 ms for a draw that took 501 ms), because the software driver runs a command when it is
// flushed, not when it is timed. `Finish` therefore brackets each pass with glFinish and a steady clock (a
// stall by design, right for software renderers and for benchmarks). `Query` uses GL_TIMESTAMP queries kept
// in a ring of frames in flight, read back only once the GPU has answered them (as Filament's
// FrameInfoManager does), so timing never stalls the pipeline: latest() is then a few frames old.
#pragma once

#include <glkit/gl.h>

#include <chrono>
#include <deque>
#include <string>
#include <vector>

namespace GLKIT_NAMESPACE::gl {

struct TimedPass {
    std::string name;
    double ms = 0.0;
};

class PassTimer {
public:
    // Frames whose queries may be pending at once; a frame beyond that waits for the oldest (a stall only
    // when the GPU is that far behind).
    static constexpr std::size_t kFramesInFlight = 4;

    enum class Clock { Finish, Query };
    explicit PassTimer(Clock clock = Clock::Finish);
    ~PassTimer();
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;

    Clock clock() const { return mClock; }
    // Passes are timed between beginFrame and endFrame; they may nest.
    void beginFrame();
    void begin(const std::string& name);
    void end();
    void endFrame();
    // Drops the frame begun (its passes, open or not, are not reported and their queries are recycled): for a
    // frame that an exception left half done, so the next beginFrame starts clean.
    void abandonFrame();
    // The passes of the newest resolved frame, in the order they began: with Finish the frame just ended;
    // with Query the newest frame whose queries have all completed, never waiting (empty before the first).
    const std::vector<TimedPass>& latest() const { return mLatest; }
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
        DebugGroup mGroup;
    };

private:
    struct Pending {
        std::string name;
        std::chrono::steady_clock::time_point start, stop;
        GLuint queries[2] = {0, 0};
    };
    using Frame = std::vector<Pending>;
    bool ready(const Frame& frame) const;
    std::vector<TimedPass> resolve(Frame& frame);  // reads (waiting if need be) and recycles its queries
    GLuint query();

    Clock mClock;
    Frame mCurrent;
    std::vector<std::size_t> mOpen;
    std::deque<Frame> mInFlight;
    std::vector<GLuint> mFreeQueries;
    std::vector<TimedPass> mLatest;
};

}  // namespace GLKIT_NAMESPACE::gl
