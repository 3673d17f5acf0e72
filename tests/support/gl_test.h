// GoogleTest fixture for GL tests: one EGL context (Mesa llvmpipe here) per test suite, KHR_debug output
// installed for each test, and any GL error fails the test that caused it.
#pragma once

#include "gl/context.h"
#include "render/renderer.h"

#include <slc/gl.h>

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace slctest {

class GLTest : public ::testing::Test {
protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;
    void TearDown() override;
    static engine::GlContext& context() { return *sContext; }
    // For a test that provokes a GL error on purpose (a shader that must not compile): forget the errors so
    // far, so that TearDown checks only what follows.
    void forgetExpectedGlErrors() { mDebug = std::make_unique<slc::gl::DebugOutput>(); }

private:
    static std::unique_ptr<engine::GlContext> sContext;  // the suite's context: GL needs one current
    std::unique_ptr<slc::gl::DebugOutput> mDebug;
};

// Render settings sized for llvmpipe: frame size, RSM and shadow-map resolutions, VPL sites; the rest default.
engine::RenderSettings smallSettings(glm::ivec2 size, int rsmSize, int shadowSize, int vplSites);

// An RGBA32F texture read back as vec4 per pixel (GL rows, bottom first).
std::vector<glm::vec4> readTexture(GLuint texture, glm::ivec2 size);

}  // namespace slctest
