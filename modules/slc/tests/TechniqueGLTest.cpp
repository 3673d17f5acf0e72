// GL test of the module's technique interface (src/technique.h), from outside the module: a technique
// written in this test-only file, registered with one line in a registry of its own, runs through the
// same context as the built-in ones (frame uniforms, VPL buffers, shaders) and reproduces `nocull` bit for
// bit; its programs join the catalogue; a uniform a program lacks is an error naming both.
#include "hand_built_inputs.h"

#include "technique.h"
#include "vpl_buffers.h"

#include <cstring>

namespace {

using slctest::HandBuiltGLTest;
class TechniqueGLTest : public HandBuiltGLTest {};

// A method value slc.h does not name: the dummy is reachable only through its own registry.
constexpr slc::Method kDummyMethod = slc::Method(100);

// The dummy: `nocull` rebuilt from the interface alone (one pixel per invocation over every live VPL).
class DummyTechnique final : public slc::detail::Technique {
public:
    static slc::ProgramDesc program() {
        return slc::ProgramDesc::computeStage("slc/slc_shade_exhaustive.comp", "dummy").define("SLC_ROULETTE", 1);
    }
    std::vector<slc::ProgramDesc> programs() const override { return {program()}; }
    void shade(slc::detail::FrameContext& frame, const slc::detail::FrameOutputs& out) override {
        frame.vpls.bind();
        out.bindImages();
        glUseProgram(frame.programs.get(program()).id());
        frame.bindSurface();
        frame.dispatchOverPixels();
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
};
std::unique_ptr<slc::detail::Technique> makeDummy(const slc::detail::TechniqueEnv&) {
    return std::make_unique<DummyTechnique>();
}

std::vector<slc::detail::TechniqueRegistration> registryWithDummy() {
    std::vector<slc::detail::TechniqueRegistration> registry = slc::detail::techniqueRegistry();
    registry.push_back({kDummyMethod, &makeDummy});  // the one registration line
    return registry;
}

TEST_F(TechniqueGLTest, ATechniqueAddedOutsideTheModuleReproducesNoCull) {
    makePlane(16);
    makeRsm(8, slctest::randomRsmTexels(11, 64));
    slc::Settings s;
    s.vplSites = 64;
    s.interleave = 2;
    s.delta = 0.02f;
    s.filter = false;
    s.method = slc::Method::NoCull;
    mSlc->render(inputs({0.1f, 0.2f, 1.0f}), s, mOut.id());
    const std::vector<glm::vec4> nocull = readOut();

    slc::ContextDesc desc;
    desc.getProcAddress = context().procAddress();
    desc.surfaceDecodeGlsl = slctest::kDecode;
    desc.timing = slc::TimingClock::Finish;
    desc.label = "slc dummy test";
    const std::unique_ptr<slc::Context> context = slc::detail::createContext(desc, registryWithDummy());
    s.method = kDummyMethod;
    context->render(inputs({0.1f, 0.2f, 1.0f}), s, mOut.id());
    const std::vector<glm::vec4> dummy = readOut();

    ASSERT_EQ(dummy.size(), nocull.size());
    int lit = 0;
    for (std::size_t i = 0; i < dummy.size(); ++i) {
        EXPECT_EQ(std::memcmp(&dummy[i], &nocull[i], sizeof(glm::vec3)), 0) << "pixel " << i;
        lit += nocull[i].x > 0.0f ? 1 : 0;
    }
    EXPECT_GT(lit, 0) << "the comparison needs lit pixels";

    // The dummy's program is part of its registry's catalogue; the built-in catalogue does not have it.
    auto hasDummy = [](const std::vector<slc::ProgramDesc>& catalogue) {
        for (const slc::ProgramDesc& p : catalogue)
            if (p.label == "dummy") return true;
        return false;
    };
    EXPECT_TRUE(hasDummy(slc::detail::programCatalog(registryWithDummy())));
    EXPECT_FALSE(hasDummy(slc::moduleProgramCatalog()));

    // A method no registry names is refused with a reason.
    s.method = slc::Method(101);
    EXPECT_THROW(context->render(inputs({0.1f, 0.2f, 1.0f}), s, mOut.id()), std::invalid_argument);
}

TEST_F(TechniqueGLTest, AMissingUniformIsAnErrorNamingProgramAndUniform) {
    slc::ShaderLibrary library = slctest::moduleLibrary();
    const slc::gl::Program& program = library.program(DummyTechnique::program());
    try {
        slc::gl::Uniform<GLuint> misspelt(program, "glossyBse");
        FAIL() << "a uniform the program lacks was accepted";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("glossyBse"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("dummy"), std::string::npos) << e.what();
    }
}

}  // namespace
