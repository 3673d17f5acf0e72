// GL test of the module's technique interface (src/technique.h), from outside the module: a technique
// written in this test-only file, registered with one line in a registry of its own, runs through the
// same context as the built-in ones (frame uniforms, VPL buffers, shaders) and reproduces `nocull` bit for
// bit; its programs join the catalogue; a uniform a program lacks is an error naming both. A second one
// brings what a new method brings, all from this file: its own GLSL (Technique::sources), its own buffer
// (at SLC_BINDING_METHOD_OWN), its own uniform, and it writes the outputs through the channel table.
#include "hand_built_inputs.h"

#include "technique.h"
#include "vpl_buffers.h"

#include <cstring>

namespace {

using slctest::HandBuiltGLTest;
class TechniqueGLTest : public HandBuiltGLTest {
protected:
    // The scene both techniques render: a plane under 64 random RSM texels, 2 x 2 classes, unfiltered;
    // returns `nocull`'s E of it and the settings (method still NoCull).
    std::vector<glm::vec4> renderNoCull(slc::Settings& s) {
        makePlane(16);
        makeRsm(8, slctest::randomRsmTexels(11, 64));
        s.vplSites = 64;
        s.interleave = 2;
        s.delta = 0.02f;
        s.filter = false;
        s.method = slc::Method::NoCull;
        mSlc->render(inputs({0.1f, 0.2f, 1.0f}), s, mOut.id());
        return readOut();
    }
    // A context over `registry`, as Context::create makes one over the module's.
    std::unique_ptr<slc::Context> contextOver(const std::vector<slc::detail::TechniqueRegistration>& registry,
                                              const char* label) {
        slc::ContextDesc desc;
        desc.getProcAddress = context().procAddress();
        desc.surfaceDecodeGlsl = slctest::kDecode;
        desc.timing = slc::TimingClock::Finish;
        desc.label = label;
        return slc::detail::createContext(desc, registry);
    }
};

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

// `nocull`, then its own pass: E ← E · scale · factors[pixel], from this file's shader, buffer and uniform.
constexpr slc::Method kScaledMethod = slc::Method(102);
constexpr const char* kScalePath = "tests/scale_irradiance.comp";
constexpr const char* kScaleGlsl = R"(
#include "common/slc_shared.glsl"
#include "slc/slc_frame.glsl"
layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(std430, binding = SLC_BINDING_METHOD_OWN) readonly buffer ScaleFactors { float factors[]; };
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform image2D outIrradiance;
uniform float scale;
void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (pixel.x >= slcSize.x || pixel.y >= slcSize.y) return;
    vec4 e = imageLoad(outIrradiance, pixel);
    imageStore(outIrradiance, pixel, vec4(e.rgb * (scale * factors[pixel.y * slcSize.x + pixel.x]), e.a));
}
)";
class ScaledTechnique final : public slc::detail::Technique {
public:
    // What the test sets: the uniform, and the buffer's factor at pixel 0 (1 elsewhere).
    static inline float sScale = 1.0f, sFirstFactor = 1.0f;

    static slc::ProgramDesc scaleProgram() { return slc::ProgramDesc::computeStage(kScalePath, "scale irradiance"); }
    std::vector<slc::ProgramDesc> programs() const override { return {DummyTechnique::program(), scaleProgram()}; }
    std::vector<slc::ShaderSource> sources() const override { return {{kScalePath, kScaleGlsl}}; }
    void shade(slc::detail::FrameContext& frame, const slc::detail::FrameOutputs& out) override {
        mNoCull.shade(frame, out);
        const glm::ivec2 size = frame.inputs.size;
        std::vector<float> factors(std::size_t(size.x) * std::size_t(size.y), 1.0f);
        factors[0] = sFirstFactor;
        mFactors = slc::gl::Buffer(frame.name("scale factors"), factors.size() * sizeof(float), factors.data());
        const slc::gl::Program& program = frame.programs.get(scaleProgram());
        const slc::gl::Uniform<float> scale(program, "scale");
        glUseProgram(program.id());
        scale.set(sScale);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, slc::shared::SLC_BINDING_METHOD_OWN, mFactors.id());
        out.bindImages();
        frame.dispatchOverPixels();
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }

private:
    DummyTechnique mNoCull;
    slc::gl::Buffer mFactors;
};

TEST_F(TechniqueGLTest, ATechniqueAddedOutsideTheModuleReproducesNoCull) {
    slc::Settings s;
    const std::vector<glm::vec4> nocull = renderNoCull(s);
    const std::unique_ptr<slc::Context> context = contextOver(registryWithDummy(), "slc dummy test");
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

TEST_F(TechniqueGLTest, ATechniqueWithItsOwnShaderBufferAndUniformRunsFromItsOwnFile) {
    slc::Settings s;
    const std::vector<glm::vec4> nocull = renderNoCull(s);

    std::vector<slc::detail::TechniqueRegistration> registry = slc::detail::techniqueRegistry();
    registry.push_back({kScaledMethod, [](const slc::detail::TechniqueEnv&) -> std::unique_ptr<slc::detail::Technique> {
                            return std::make_unique<ScaledTechnique>();
                        }});  // the one registration line
    const std::unique_ptr<slc::Context> scaled = contextOver(registry, "slc scaled test");
    s.method = kScaledMethod;
    slc::Outputs outputs;
    outputs[slc::Output::Irradiance] = mOut.id();

    // Scale 1, factors 1: nocull's bits. Scale 2 (exact in float), factor 0.5 at pixel 0: twice nocull's E
    // everywhere but there, where it is nocull's: the uniform and the buffer both reach the shader.
    ScaledTechnique::sScale = 1.0f;
    ScaledTechnique::sFirstFactor = 1.0f;
    scaled->render(inputs({0.1f, 0.2f, 1.0f}), s, outputs);
    const std::vector<glm::vec4> same = readOut();
    ScaledTechnique::sScale = 2.0f;
    ScaledTechnique::sFirstFactor = 0.5f;
    scaled->render(inputs({0.1f, 0.2f, 1.0f}), s, outputs);
    const std::vector<glm::vec4> twice = readOut();
    ASSERT_EQ(same.size(), nocull.size());
    ASSERT_EQ(twice.size(), nocull.size());
    int lit = 0;
    for (std::size_t i = 0; i < nocull.size(); ++i) {
        EXPECT_EQ(std::memcmp(&same[i], &nocull[i], sizeof(glm::vec3)), 0) << "pixel " << i;
        const glm::vec3 expected = glm::vec3(nocull[i]) * (i == 0 ? 1.0f : 2.0f);
        EXPECT_EQ(std::memcmp(&twice[i], &expected, sizeof(glm::vec3)), 0) << "pixel " << i;
        lit += nocull[i].x > 0.0f ? 1 : 0;
    }
    EXPECT_GT(nocull[0].x, 0.0f) << "pixel 0 must be lit to show the buffer's factor";
    EXPECT_GT(lit, 1) << "the comparison needs lit pixels";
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
