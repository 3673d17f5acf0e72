// The GLFW back end: an X11 window with a 4.5 core context (CTest runs this under xvfb-run).
#include "gl/context.h"

#include <glkit/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace {

TEST(GlfwContextGLTest, WindowWithCore45Context) {
    std::unique_ptr<engine::GlContext> context;
    ASSERT_NO_THROW(context = engine::createContext({engine::Backend::Glfw, 128, 96, true, "SLC test"}));
    ASSERT_NE(context->window(), nullptr);
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 45);
    // Clear the default framebuffer and read it back: the window's surface is real.
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char pixel[4] = {0, 0, 0, 0};
    glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    EXPECT_NEAR(pixel[0], 64, 1);
    EXPECT_NEAR(pixel[1], 128, 1);
    EXPECT_NEAR(pixel[2], 191, 1);
    context->swapBuffers();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
