#include <slc/timer.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace slc {

bool isSoftwareRenderer(const std::string& glRenderer) {
    std::string lower = glRenderer;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "swiftshader", "software"})
        if (lower.find(name) != std::string::npos) return true;
    return false;
}

TimingClock resolveTimingClock(TimingClock requested, const std::string& glRenderer) {
    if (requested != TimingClock::Auto) return requested;
    return isSoftwareRenderer(glRenderer) ? TimingClock::Finish : TimingClock::Query;
}

const char* toString(TimingClock clock) {
    switch (clock) {
    case TimingClock::Auto: return "auto";
    case TimingClock::Finish: return "finish";
    case TimingClock::Query: return "query";
    }
    return "auto";
}

PassTimer::PassTimer(TimingClock clock) : mClock(clock) {
    if (mClock == TimingClock::Auto) throw std::invalid_argument("PassTimer needs a resolved clock");
}

PassTimer::~PassTimer() {
    for (Pending& pass : mPending)
        if (pass.queries[0]) glDeleteQueries(2, pass.queries);
}

void PassTimer::begin(const std::string& name) {
    Pending pass;
    pass.name = name;
    if (mClock == TimingClock::Finish) {
        glFinish();
        pass.start = std::chrono::steady_clock::now();
    } else {
        glCreateQueries(GL_TIMESTAMP, 2, pass.queries);
        glQueryCounter(pass.queries[0], GL_TIMESTAMP);
    }
    mOpen.push_back(mPending.size());
    mPending.push_back(std::move(pass));
}

void PassTimer::end() {
    if (mOpen.empty()) throw std::logic_error("PassTimer::end without begin");
    Pending& pass = mPending[mOpen.back()];
    mOpen.pop_back();
    if (mClock == TimingClock::Finish) {
        glFinish();
        pass.stop = std::chrono::steady_clock::now();
    } else {
        glQueryCounter(pass.queries[1], GL_TIMESTAMP);
    }
}

std::vector<PassTime> PassTimer::collect() {
    if (!mOpen.empty()) throw std::logic_error("PassTimer::collect with a pass still open");
    std::vector<PassTime> out;
    for (Pending& pass : mPending) {
        PassTime time{pass.name, 0.0};
        if (mClock == TimingClock::Finish) {
            time.ms = std::chrono::duration<double, std::milli>(pass.stop - pass.start).count();
        } else {
            GLuint64 start = 0, stop = 0;
            glGetQueryObjectui64v(pass.queries[0], GL_QUERY_RESULT, &start);
            glGetQueryObjectui64v(pass.queries[1], GL_QUERY_RESULT, &stop);
            glDeleteQueries(2, pass.queries);
            time.ms = double(stop - start) * 1e-6;
        }
        out.push_back(time);
    }
    mPending.clear();
    return out;
}

}  // namespace slc
