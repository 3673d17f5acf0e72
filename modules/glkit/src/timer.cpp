#include <glkit/timer.h>

#include <stdexcept>

namespace GLKIT_NAMESPACE::gl {

PassTimer::PassTimer(Clock clock) : mClock(clock) {}

PassTimer::~PassTimer() {
    for (Frame& frame : mInFlight)
        for (Pending& pass : frame) mFreeQueries.insert(mFreeQueries.end(), pass.queries, pass.queries + 2);
    for (Pending& pass : mCurrent)
        if (pass.queries[0]) mFreeQueries.insert(mFreeQueries.end(), pass.queries, pass.queries + 2);
    if (!mFreeQueries.empty() && !ForgetNamesScope::active())
        glDeleteQueries(GLsizei(mFreeQueries.size()), mFreeQueries.data());
}

GLuint PassTimer::query() {
    if (mFreeQueries.empty()) {
        GLuint id = 0;
        glCreateQueries(GL_TIMESTAMP, 1, &id);
        return id;
    }
    const GLuint id = mFreeQueries.back();
    mFreeQueries.pop_back();
    return id;
}

void PassTimer::beginFrame() {
    if (!mOpen.empty() || !mCurrent.empty()) throw std::logic_error("PassTimer::beginFrame inside a frame");
}

void PassTimer::begin(const std::string& name) {
    Pending pass;
    pass.name = name;
    if (mClock == Clock::Finish) {
        glFinish();
        pass.start = std::chrono::steady_clock::now();
    } else {
        pass.queries[0] = query();
        pass.queries[1] = query();
        glQueryCounter(pass.queries[0], GL_TIMESTAMP);
    }
    mOpen.push_back(mCurrent.size());
    mCurrent.push_back(std::move(pass));
}

void PassTimer::end() {
    if (mOpen.empty()) throw std::logic_error("PassTimer::end without begin");
    Pending& pass = mCurrent[mOpen.back()];
    mOpen.pop_back();
    if (mClock == Clock::Finish) {
        glFinish();
        pass.stop = std::chrono::steady_clock::now();
    } else {
        glQueryCounter(pass.queries[1], GL_TIMESTAMP);
    }
}

void PassTimer::abandonFrame() {
    for (Pending& pass : mCurrent)
        if (pass.queries[0]) mFreeQueries.insert(mFreeQueries.end(), pass.queries, pass.queries + 2);
    mCurrent.clear();
    mOpen.clear();
}

bool PassTimer::ready(const Frame& frame) const {
    if (mClock == Clock::Finish || frame.empty()) return true;
    // Queries complete in order, so the frame's last stamp answers for all of them.
    GLuint available = GL_FALSE;
    glGetQueryObjectuiv(frame.back().queries[1], GL_QUERY_RESULT_AVAILABLE, &available);
    return available == GL_TRUE;
}

std::vector<TimedPass> PassTimer::resolve(Frame& frame) {
    std::vector<TimedPass> out;
    for (Pending& pass : frame) {
        TimedPass time{pass.name, 0.0};
        if (mClock == Clock::Finish) {
            time.ms = std::chrono::duration<double, std::milli>(pass.stop - pass.start).count();
        } else {
            GLuint64 start = 0, stop = 0;
            glGetQueryObjectui64v(pass.queries[0], GL_QUERY_RESULT, &start);
            glGetQueryObjectui64v(pass.queries[1], GL_QUERY_RESULT, &stop);
            mFreeQueries.insert(mFreeQueries.end(), pass.queries, pass.queries + 2);
            time.ms = double(stop - start) * 1e-6;
        }
        out.push_back(time);
    }
    return out;
}

void PassTimer::endFrame() {
    if (!mOpen.empty()) throw std::logic_error("PassTimer::endFrame with a pass still open");
    mInFlight.push_back(std::move(mCurrent));
    mCurrent.clear();
    // Resolve every frame that has answered, oldest first; wait only when too many are in flight.
    while (!mInFlight.empty() && (ready(mInFlight.front()) || mInFlight.size() > kFramesInFlight)) {
        mLatest = resolve(mInFlight.front());
        mInFlight.pop_front();
    }
}

void PassTimer::waitForAll() {
    while (!mInFlight.empty()) {
        mLatest = resolve(mInFlight.front());
        mInFlight.pop_front();
    }
}

}  // namespace GLKIT_NAMESPACE::gl
