// GoogleTest fixture for GL tests: one EGL context (Mesa llvmpipe here) per test suite, KHR_debug output
// installed for each test, and any GL error fails the test that caused it.
//
// Header-only, so it compiles against whichever glkit copy the test links, and loads that copy's loader:
// the engine's (engine::gl) in the engine's tests, the module's own (slc::gl, through slc_internals) in the
// module's tests. The context itself (engine/gl/context.h) is GL-free.
#pragma once

#include "gl/context.h"

#include <glkit/gl.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace slctest {

namespace kit = GLKIT_NAMESPACE::gl;

class GLTest : public ::testing::Test {
public:
    // The suite's context (public: helpers outside a test body build renderers on it).
    static engine::GlContext& context() { return *sContext; }

protected:
    static void SetUpTestSuite() {
        if (sContext) return;
        sContext = engine::createContext({engine::Backend::Egl, 0, 0, false, nullptr});
        kit::loadEntryPoints(sContext->procAddress());
    }
    static void TearDownTestSuite() { sContext.reset(); }
    void SetUp() override {
        ASSERT_TRUE(sContext) << "no GL context";
        sContext->makeCurrent();
        mDebug = std::make_unique<kit::DebugOutput>();
    }
    void TearDown() override {
        glFinish();
        if (mDebug) {
            EXPECT_EQ(mDebug->errorCount(), 0)
                << "GL errors, first: " << (mDebug->errors().empty() ? "" : mDebug->errors().front());
        }
        mDebug.reset();
    }
    // For a test that provokes a GL error on purpose (a shader that must not compile): forget the errors so
    // far, so that TearDown checks only what follows.
    void forgetExpectedGlErrors() { mDebug = std::make_unique<kit::DebugOutput>(); }

private:
    inline static std::unique_ptr<engine::GlContext> sContext;  // the suite's context: GL needs one current
    std::unique_ptr<kit::DebugOutput> mDebug;
};

// An RGBA32F texture read back as vec4 per pixel (GL rows, bottom first).
inline std::vector<glm::vec4> readTexture(GLuint texture, glm::ivec2 size) {
    std::vector<glm::vec4> out(std::size_t(size.x) * std::size_t(size.y));
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(glm::vec4)), out.data());
    return out;
}

}  // namespace slctest
