// Each headless GL back end gives a 4.5 core context with the DSA entry points loaded through its own
// get-proc function. (The GLFW window runs in GlfwContextGLTest, under Xvfb.)
#include "gl/context.h"

#include <glkit/gl.h>

#include <gtest/gtest.h>

namespace {

void expectCore45(engine::Backend backend) {
    std::unique_ptr<engine::GlContext> context;
    ASSERT_NO_THROW(context = engine::createContext({backend, 0, 0, false, nullptr})) << engine::toString(backend);
    EXPECT_EQ(context->backend(), backend);
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_GE(major * 10 + minor, 45);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    // Debug output reaches the callback (OSMesa has no debug-context flag, but KHR_debug works there too),
    // and a provoked GL error is counted.
    {
        int received = 0;
        engine::gl::DebugOutput debug([&](GLenum, GLenum, const std::string&) { ++received; });
        glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 1, GL_DEBUG_SEVERITY_HIGH, -1, "probe");
        EXPECT_EQ(received, 1);
        glBindBuffer(GL_ARRAY_BUFFER, 123456);  // not a buffer name: GL_INVALID_OPERATION
        EXPECT_EQ(debug.errorCount(), 1);
        glGetError();
    }
    ASSERT_NE(glCreateBuffers, nullptr);
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    EXPECT_NE(buffer, 0u);
    glDeleteBuffers(1, &buffer);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_FALSE(context->renderer().empty());
}

TEST(ContextGLTest, EglSurfaceless) { expectCore45(engine::Backend::EglSurfaceless); }
TEST(ContextGLTest, EglDevice) { expectCore45(engine::Backend::EglDevice); }
TEST(ContextGLTest, OSMesa) { expectCore45(engine::Backend::OSMesa); }

TEST(ContextGLTest, AutoPicksEgl) {
    auto context = engine::createContext({engine::Backend::Auto, 0, 0, false, nullptr});
    EXPECT_TRUE(context->backend() == engine::Backend::EglSurfaceless ||
                context->backend() == engine::Backend::EglDevice);
}

}  // namespace
