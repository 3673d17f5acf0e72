#include "gl_test.h"

namespace slctest {

std::unique_ptr<engine::GlContext> GLTest::sContext;

void GLTest::SetUpTestSuite() {
    if (!sContext) sContext = engine::createContext({engine::Backend::Egl, 0, 0, false, nullptr});
}

void GLTest::TearDownTestSuite() { sContext.reset(); }

void GLTest::SetUp() {
    ASSERT_TRUE(sContext) << "no GL context";
    sContext->makeCurrent();
    mDebug = std::make_unique<slc::gl::DebugOutput>();
}

void GLTest::TearDown() {
    glFinish();
    if (mDebug) {
        EXPECT_EQ(mDebug->errorCount(), 0) << "GL errors, first: "
                                            << (mDebug->errors().empty() ? "" : mDebug->errors().front());
    }
    mDebug.reset();
}

engine::RenderSettings smallSettings(glm::ivec2 size, int rsmSize, int shadowSize, int vplSites) {
    engine::RenderSettings settings;
    settings.size = size;
    settings.rsmSize = rsmSize;
    settings.shadowSize = shadowSize;
    settings.slc.vplSites = vplSites;
    return settings;
}

std::vector<glm::vec4> readTexture(GLuint texture, glm::ivec2 size) {
    std::vector<glm::vec4> out(std::size_t(size.x) * std::size_t(size.y));
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(glm::vec4)), out.data());
    return out;
}

}  // namespace slctest
