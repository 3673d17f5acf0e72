// GL tests of the module on hand-built inputs: a G-buffer plane and an RSM of known texels, so every
// expected value is computed here from first principles, not by the code under test.
//
// Set-up: view = proj = identity, so NDC is world space. The G-buffer is the plane z = 0 (window depth 0.5)
// facing +z over x, y ∈ [−1, 1]; the RSM is a few texels with chosen positions, normals and fluxes.
#include "hand_built_inputs.h"

#include "technique.h"
#include "vpl_buffers.h"

#include <glkit/timer.h>

#include <glkit/shader.h>
#include <slc/shared.h>
#include <slc/rsm.h>
#include <slc/slc.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <map>
#include <random>

namespace {

using slctest::RsmTexel;
using SlcGLTest = slctest::HandBuiltGLTest;
using slctest::kDecode;

// Textbook GGX with separable-form Λ and the height-correlated G2 = 1/(1 + Λ_i + Λ_o): written here from
// the definitions, independently of the shared header's stable forms.
glm::vec3 textbookGlossyIntensity(glm::vec3 n, glm::vec3 wi, glm::vec3 wo, float alpha, glm::vec3 f0, glm::vec3 flux) {
    const float zi = glm::dot(n, wi), zo = glm::dot(n, wo);
    if (zi <= 0 || zo <= 0) return glm::vec3(0);
    const glm::vec3 h = glm::normalize(wi + wo);
    const float c = glm::dot(n, h);
    const float d = alpha * alpha / (glm::pi<float>() * std::pow(c * c * (alpha * alpha - 1) + 1, 2.0f));
    auto lambda = [&](float z) { return 0.5f * (-1 + std::sqrt(1 + alpha * alpha * (1 - z * z) / (z * z))); };
    const float g2 = 1 / (1 + lambda(zi) + lambda(zo));
    const glm::vec3 f = f0 + (1.0f - f0) * std::pow(1 - glm::dot(wi, h), 5.0f);
    return flux * f * (g2 * d / (4 * zi * zo)) * zo;
}

TEST_F(SlcGLTest, ReferenceOfOneVplMatchesAnalyticEvaluation) {
    makePlane(32);
    RsmTexel t;
    t.position = {0.2f, -0.1f, 0.5f};
    t.normal = {0.0f, 0.0f, -1.0f};
    t.flux = {2.0f, 1.0f, 0.5f};
    t.base = {0.8f, 0.6f, 0.4f};
    t.roughness = 0.6f;
    t.metallic = 0.3f;
    t.specular = 1.0f;
    makeRsm(1, {t});
    const glm::vec3 lightDirection(-0.3f, -0.1f, 1.0f);  // shines up at the VPL, which faces down
    slc::Settings s;
    s.method = slc::Method::Reference;
    s.vplSites = 1;
    s.interleave = 1;
    s.filter = false;
    mSlc->render(inputs(lightDirection), s, mOut.id());
    const slc::FrameStats stats = mSlc->stats();
    ASSERT_EQ(stats.diffuseVpls, 1);
    ASSERT_EQ(stats.glossyVpls, 1);
    const auto out = readOut();

    const glm::vec3 wi = -glm::normalize(lightDirection);
    const float alpha = t.roughness * t.roughness;
    const glm::vec3 rho = t.base * (1.0f - t.metallic);
    const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), t.base, t.metallic);
    double worst = 0.0;
    for (int y = 0; y < mSize; ++y)
        for (int x = 0; x < mSize; ++x) {
            const glm::vec3 p = pixelPosition(x, y);
            const glm::vec3 d = p - t.position;
            const float l = glm::length(d);
            const glm::vec3 wo = d / l;
            const glm::vec3 intensity = t.flux * rho * std::max(glm::dot(t.normal, wo), 0.0f) / glm::pi<float>() +
                                        textbookGlossyIntensity(t.normal, wi, wo, alpha, f0, t.flux);
            const glm::vec3 expected = intensity / (l * l) * std::max(-wo.z, 0.0f);
            for (int c = 0; c < 3; ++c) {
                const double got = out[std::size_t(y * mSize + x)][c];
                // float32 evaluation of both forms: a few ulps of ~20 operations; 1e-4 relative.
                worst = std::max(worst, std::abs(got - expected[c]) / std::max(double(expected[c]), 1e-12));
            }
        }
    EXPECT_LT(worst, 1e-4);
}

TEST_F(SlcGLTest, GlslAndCppGiveTheSameVplsAndBounds) {
    makePlane(8);
    const int rsm = 8;
    const std::vector<RsmTexel> texels = slctest::randomRsmTexels(5, rsm * rsm);
    makeRsm(rsm, texels);
    const glm::vec3 lightDirection(0.1f, 0.2f, 1.0f);
    // K = 2, and K = 4 with glossy groups of 2 × 2 (each glossy VPL carries its group's flux scale).
    for (auto [k, kg] : {std::pair{2, 2}, std::pair{4, 2}}) {
        SCOPED_TRACE("K = " + std::to_string(k) + ", K_g = " + std::to_string(kg));
        slc::Settings s;
        s.vplSites = rsm * rsm;  // one site per texel: the site's texel is known
        s.interleave = k;
        s.glossyInterleave = kg;
        s.seed = 77;
        s.vplSeed = 3;
        s.delta = 0.01f;
        mSlc->render(inputs(lightDirection), s, mOut.id());
        const auto vpls = mSlc->dumpVpls();
        ASSERT_FALSE(vpls.empty());
        const auto slots = slc::classSlots(s.vplSites, s.interleave, kg);
        const auto groups = slc::glossyGroupSlots(s.vplSites, s.interleave, kg);
        const glm::ivec2 grid = slc::siteGrid(s.vplSites);
        int glossy = 0;
        for (const slc::Vpl& v : vpls) {
            const int sx = int(v.site) % grid.x, sy = int(v.site) / grid.x;  // one texel per site (8×8 over 8×8)
            const RsmTexel& t = texels[std::size_t(sy * rsm + sx)];
            const float scale = v.glossy ? groups[std::size_t(slc::glossyGroup(v.interleaveClass, k, kg))].fluxScale
                                         : slots[std::size_t(v.interleaveClass)].fluxScale;
            if (v.glossy) {
                EXPECT_EQ(slc::shared::slcCanonicalClass(v.interleaveClass, k, kg), v.interleaveClass);
            }
            using namespace slc::shared;
            EXPECT_LT(glm::length(v.position - t.position), 1e-6f);
            EXPECT_LT(glm::length(v.flux - t.flux * scale), 1e-5f * glm::length(t.flux * scale));
            EXPECT_FLOAT_EQ(v.xi, slcVplXi(s.seed, slcVplId(v.site, v.glossy ? SLC_KIND_GLOSSY : SLC_KIND_DIFFUSE)));
            // Rebuild the record from the dumped inputs and run the C++ copy of the range pass.
            SlcVpl in{};
            in.positionKind = vec4(v.position, float(v.glossy ? SLC_KIND_GLOSSY : SLC_KIND_DIFFUSE));
            in.normalSite = vec4(v.normal, float(v.site));
            in.wiXi = vec4(v.wi, 1.0f);
            in.fluxRange = vec4(v.flux, 0.0f);
            in.albedoAlpha = vec4(v.albedo, v.alpha);
            in.f0 = vec4(v.f0, 1.0f);
            const SlcVpl cpu = slcAssignRange(in, s.delta, v.xi);
            auto rel = [](float a, float b) { return std::abs(a - b) / std::max(std::abs(b), 1e-20f); };
            EXPECT_LT(rel(v.range, cpu.fluxRange.w), 1e-5f);
            EXPECT_LT(glm::length(v.center - glm::vec3(cpu.centerExtent)),
                      1e-5f * (glm::length(v.center) + cpu.centerExtent.w));
            if (v.glossy) {
                ++glossy;
                EXPECT_LT(rel(v.a, cpu.centerExtent.w), 1e-5f);
                EXPECT_LT(rel(v.b, cpu.axisB.w), 1e-5f);
                EXPECT_LT(glm::length(v.axis - glm::vec3(cpu.axisB)), 1e-5f);
            } else {
                EXPECT_LT(rel(v.radius, cpu.centerExtent.w), 1e-5f);
            }
        }
        EXPECT_GT(glossy, 0);
    }
}

TEST_F(SlcGLTest, SceneWithoutGlossySurfacesSkipsGlossyWork) {
    makePlane(8);
    makeGreyRsm(2);
    slc::FrameInputs in = inputs({0, 0, 1});
    in.sceneVplKinds = slc::VplKinds::Diffuse;
    slc::Settings s;
    s.vplSites = 4;
    s.interleave = 1;
    mSlc->render(in, s, mOut.id());
    const slc::FrameStats stats = mSlc->stats();
    EXPECT_EQ(stats.glossyVpls, 0);
    EXPECT_EQ(stats.diffuseVpls, 4);
    const auto& skipped = stats.skippedPasses;
    EXPECT_NE(std::find(skipped.begin(), skipped.end(), "glossy_vpl_generation"), skipped.end());
    EXPECT_NE(std::find(skipped.begin(), skipped.end(), "glossy_shading"), skipped.end());
}

TEST_F(SlcGLTest, MissingHardwareConservativeRasterFailsClearly) {
    if (SLC_GLAD_GL_NV_conservative_raster || SLC_GLAD_GL_INTEL_conservative_rasterization)
        GTEST_SKIP() << "this driver has hardware conservative rasterization";
    makePlane(8);
    makeGreyRsm(1);
    slc::Settings s;
    s.vplSites = 1;
    s.interleave = 1;
    s.method = slc::Method::Clustered;
    s.conservative = slc::Conservative::Hardware;
    try {
        mSlc->render(inputs({0, 0, 1}), s, mOut.id());
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("conservative"), std::string::npos) << e.what();
    }
    s.conservative = slc::Conservative::Auto;  // falls back to the emulation
    EXPECT_NO_THROW(mSlc->render(inputs({0, 0, 1}), s, mOut.id()));
    EXPECT_EQ(mSlc->stats().conservative, "gs");
}

// As catalogued (the VPL records read from storage blocks) and fetching them as buffer texels (the usual
// path, vpl_buffers.h).
TEST_F(SlcGLTest, EveryModuleProgramCompilesAndLinks) {
    slc::ShaderLibrary library = slctest::moduleLibrary();
    for (slc::ProgramDesc desc : slc::moduleProgramCatalog()) {
        EXPECT_NO_THROW(library.program(desc)) << desc.label;
        desc.define("SLC_VPL_TEXELS", 1);
        EXPECT_NO_THROW(library.program(desc)) << desc.label << " (VPL texels)";
    }
}

// VPL buffers beyond one storage block are read through windows (vpl_buffers.h): every program built with
// SLC_VPL_WINDOWED links, and the busiest declares exactly kMaxWindowedProgramBlocks storage blocks, the
// number VplBuffers checks the driver's per-stage limits against (a larger constant would refuse drivers
// that can run the windows, a smaller one would let a driver fail at link time). Drivers count every
// declared std430 block, so the program's active blocks are what a stage of it holds (a raster program's
// count, over its stages, can only be larger).
TEST_F(SlcGLTest, EveryModuleProgramLinksWithVplWindowsWithinTheirBlockCount) {
    slc::ShaderLibrary library = slctest::moduleLibrary();
    GLint busiest = 0;
    std::string busiestLabel;
    for (slc::ProgramDesc desc : slc::moduleProgramCatalog()) {
        desc.define("SLC_VPL_WINDOWED", 1);
        const slc::gl::Program* program = nullptr;
        ASSERT_NO_THROW(program = &library.program(desc)) << desc.label;
        GLint blocks = 0;
        glGetProgramInterfaceiv(program->id(), GL_SHADER_STORAGE_BLOCK, GL_ACTIVE_RESOURCES, &blocks);
        if (blocks > busiest) {
            busiest = blocks;
            busiestLabel = desc.label;
        }
    }
    EXPECT_EQ(busiest, slc::detail::kMaxWindowedProgramBlocks) << "busiest: " << busiestLabel;
}

TEST_F(SlcGLTest, QueryTimingResolvesFramesLaterWithoutWaiting) {
    slc::ContextDesc desc;
    desc.getProcAddress = context().procAddress();
    desc.surfaceDecodeGlsl = kDecode;
    desc.timing = slc::TimingClock::Query;
    const std::unique_ptr<slc::Context> context = slc::Context::create(desc);
    ASSERT_EQ(context->timingClock(), slc::TimingClock::Query);
    makePlane(8);
    makeGreyRsm(2);
    slc::Settings s;
    s.vplSites = 4;
    s.interleave = 1;
    // Frames beyond the ring's depth must have resolved the oldest ones, answered or not.
    for (std::size_t frame = 0; frame <= slc::gl::PassTimer::kFramesInFlight; ++frame)
        context->render(inputs({0, 0, 1}), s, mOut.id());
    auto names = [](const std::vector<slc::PassTime>& passes) {
        std::vector<std::string> out;
        for (const slc::PassTime& p : passes) {
            EXPECT_GE(p.ms, 0.0) << p.name;
            out.push_back(p.name);
        }
        return out;
    };
    // `tiled` also times its passes as parts of cull_shade.
    const std::vector<std::string> expected = {"vpl_generation",
                                               "vpl_generation.generate",
                                               "vpl_generation.range",
                                               "cull_shade",
                                               "cull_shade.depth",
                                               "cull_shade.bounds",
                                               "cull_shade.coarse",
                                               "cull_shade.cull",
                                               "cull_shade.refine",
                                               "cull_shade.shade",
                                               "filter"};
    EXPECT_EQ(names(context->passTimes()), expected);
    // stats() waits for the last frame's queries.
    EXPECT_EQ(names(context->stats().passes), expected);
}

// A frame that an exception leaves half done (a pass open, others closed) made every later frame fail with
// "PassTimer::beginFrame inside a frame": the context was unusable after one error. abandonFrame (which the
// context calls when a frame throws) drops it; the next frame reports only its own passes.
TEST_F(SlcGLTest, AFrameLeftByAnExceptionDoesNotBreakTheTimersNextFrame) {
    for (slc::gl::PassTimer::Clock clock : {slc::gl::PassTimer::Clock::Finish, slc::gl::PassTimer::Clock::Query}) {
        slc::gl::PassTimer timer(clock);
        timer.beginFrame();
        try {
            slc::gl::PassTimer::Scope done(timer, "done");
            slc::gl::PassTimer::Scope failing(timer, "failing");
            throw std::runtime_error("a pass failed");
        } catch (const std::runtime_error&) {
            timer.abandonFrame();
        }
        timer.beginFrame();  // threw std::logic_error before
        { slc::gl::PassTimer::Scope next(timer, "next"); }
        timer.endFrame();
        timer.waitForAll();
        ASSERT_EQ(timer.latest().size(), 1u);
        EXPECT_EQ(timer.latest()[0].name, "next");
    }
}

// Destroying a Context after its GL context was gone crashed in its destructor's GL calls. release() makes
// the destruction forget the names instead: here (the GL context still alive, so the names can be looked
// at) every buffer, texture and program the context made is still there after it was destroyed, where a
// destruction without release() deletes them all: a released context's destruction calls no glDelete*.
TEST_F(SlcGLTest, AReleasedContextForgetsItsNamesInsteadOfDeletingThem) {
    makePlane(8);
    makeGreyRsm(2);
    constexpr GLuint kScannedNames = 4096;  // far above what a context and this fixture create
    auto live = [] {
        std::vector<std::pair<char, GLuint>> names;
        for (GLuint id = 1; id < kScannedNames; ++id) {
            if (glIsBuffer(id)) names.emplace_back('b', id);
            if (glIsTexture(id)) names.emplace_back('t', id);
            if (glIsProgram(id)) names.emplace_back('p', id);
        }
        return names;
    };
    auto made = [&](const std::vector<std::pair<char, GLuint>>& before) {
        std::vector<std::pair<char, GLuint>> now = live(), out;
        std::set_difference(now.begin(), now.end(), before.begin(), before.end(), std::back_inserter(out));
        return out;
    };
    slc::ContextDesc desc;
    desc.getProcAddress = context().procAddress();
    desc.surfaceDecodeGlsl = kDecode;
    slc::Settings s;
    s.vplSites = 4;
    s.interleave = 1;
    for (bool release : {false, true}) {
        const auto before = live();
        std::unique_ptr<slc::Context> c = slc::Context::create(desc);
        c->render(inputs({0, 0, 1}), s, mOut.id());
        const auto owned = made(before);
        ASSERT_GT(owned.size(), 5u) << "the context made no GL objects to look at";
        if (release) {
            c->release();
            EXPECT_THROW(c->render(inputs({0, 0, 1}), s, mOut.id()), std::logic_error);
        }
        c.reset();
        const auto left = made(before);
        if (release) {
            EXPECT_EQ(left, owned) << "a released context deleted names";
            for (const auto& [kind, id] : left) {  // the test's own clean-up: this GL context lives on
                if (kind == 'b') glDeleteBuffers(1, &id);
                if (kind == 't') glDeleteTextures(1, &id);
                if (kind == 'p') glDeleteProgram(id);
            }
        } else {
            EXPECT_TRUE(left.empty()) << left.size() << " names outlived the context";
        }
    }
}

// ~Rsm after the GL context was gone segfaulted in deleteFramebuffer, even after Context::release(): an
// Rsm has its own release(). Released, its destruction leaves its textures and framebuffer in place (the
// names went with the GL context); not released, it deletes them.
TEST_F(SlcGLTest, AReleasedRsmForgetsItsNamesInsteadOfDeletingThem) {
    for (bool release : {false, true}) {
        auto rsm = std::make_unique<slc::Rsm>(context().procAddress(), glm::ivec2(4, 4));
        const GLuint framebuffer = rsm->framebuffer(), texture = rsm->texture(2), depth = rsm->depth();
        if (release) {
            rsm->release();
            EXPECT_THROW(rsm->framebuffer(), std::logic_error);
            slc::FrameInputs in;
            EXPECT_THROW(rsm->fill(in), std::logic_error);
        }
        rsm.reset();
        EXPECT_EQ(bool(glIsFramebuffer(framebuffer)), release);
        EXPECT_EQ(bool(glIsTexture(texture)), release);
        EXPECT_EQ(bool(glIsTexture(depth)), release);
        if (release) {  // the test's own clean-up: this GL context lives on
            glDeleteFramebuffers(1, &framebuffer);
            const GLuint textures[] = {texture, depth};
            glDeleteTextures(2, textures);
        }
    }
}

// The per-pixel counters of a frame past the largest storage block were allocated and bound unchecked.
TEST_F(SlcGLTest, CountersPastTheStorageBlockLimitAreAClearError) {
    const std::size_t perPixel = slc::shared::SLC_COUNTERS_PER_PIXEL * sizeof(std::uint32_t);
    const int size = int(std::ceil(std::sqrt(double(slc::gl::maxStorageBlockBytes()) / double(perPixel)))) + 1;
    GLint maxTexture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    if (size > maxTexture) GTEST_SKIP() << "the storage-block limit needs a frame larger than the largest texture";
    makePlane(size);
    makeGreyRsm(1);
    slc::Settings s;
    s.vplSites = 1;
    s.interleave = 1;
    s.counters = true;
    try {
        mSlc->render(inputs({0, 0, 1}), s, mOut.id());
        FAIL() << "counters for " << size << "x" << size << " pixels were accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("counters"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("storage block"), std::string::npos) << e.what();
    }
    s.counters = false;  // the same frame without counters renders
    EXPECT_NO_THROW(mSlc->render(inputs({0, 0, 1}), s, mOut.id()));
}

// A render whose textures do not fit was silent: E = 0 (an image unit ignores an incomplete or mismatched
// texture) and no error. Each mistake now throws naming the field.
TEST_F(SlcGLTest, TexturesThatDoNotFitAreErrorsNamingTheField) {
    makePlane(8);
    makeGreyRsm(2);
    slc::Settings s;
    s.vplSites = 4;
    s.interleave = 1;
    auto why = [&](const slc::FrameInputs& in, GLuint out) -> std::string {
        try {
            mSlc->render(in, s, out);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(why(inputs({0, 0, 1}), mOut.id()), "");
    // The output: RGBA16F, a mutable texture with the default (mipmapping) min filter, too small, no texture.
    slc::gl::Texture half("half-float output", GL_RGBA16F, 8, 8);
    EXPECT_NE(why(inputs({0, 0, 1}), half.id()).find("outIrradiance is RGBA16F"), std::string::npos);
    GLuint mutableTexture = 0;
    glGenTextures(1, &mutableTexture);
    glBindTexture(GL_TEXTURE_2D, mutableTexture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 8, 8, 0, GL_RGBA, GL_FLOAT, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    EXPECT_NE(why(inputs({0, 0, 1}), mutableTexture).find("incomplete"), std::string::npos);
    glTextureParameteri(mutableTexture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    EXPECT_EQ(why(inputs({0, 0, 1}), mutableTexture), "") << "complete once its filter needs no mipmaps";
    glDeleteTextures(1, &mutableTexture);
    slc::gl::Texture small("small output", GL_RGBA32F, 4, 8);
    EXPECT_NE(why(inputs({0, 0, 1}), small.id()).find("smaller than FrameInputs::size"), std::string::npos);
    EXPECT_NE(why(inputs({0, 0, 1}), 987654u).find("outIrradiance (GL name 987654) is not a texture"),
              std::string::npos);
    // Inputs: a size larger than the G-buffer, an RSM of the wrong format or size.
    slc::FrameInputs in = inputs({0, 0, 1});
    in.size = {16, 8};
    slc::gl::Texture wide("wide output", GL_RGBA32F, 16, 8);
    EXPECT_NE(why(in, wide.id()).find("FrameInputs::gbuffer[0] is 8x8, smaller than FrameInputs::size 16x8"),
              std::string::npos)
        << why(in, wide.id());
    in = inputs({0, 0, 1});
    slc::gl::Texture halfFlux("half-float flux", GL_RGBA16F, 2, 2);
    in.rsm[2] = halfFlux.id();
    EXPECT_NE(why(in, mOut.id()).find("FrameInputs::rsm[2] is RGBA16F; it must be RGBA32F"), std::string::npos);
    in = inputs({0, 0, 1});
    in.rsmSize = {4, 4};
    EXPECT_NE(why(in, mOut.id()).find("not FrameInputs::rsmSize 4x4"), std::string::npos);
    // Silent E = 0 before: a 2D array where the module samples a 2D texture, the output also given as an
    // input, a slot the decode reads passed as 0 (the unit then held whatever the host left there).
    slc::gl::Texture layered("layered G-buffer", GL_RGBA32F, 8, 8, 2);
    in = inputs({0, 0, 1});
    in.gbuffer[0] = layered.id();
    EXPECT_NE(
        why(in, mOut.id())
            .find("FrameInputs::gbuffer[0] (GL name " + std::to_string(layered.id()) + ") is not a GL_TEXTURE_2D"),
        std::string::npos)
        << why(in, mOut.id());
    // Its target by name (it read "0x8c1a").
    EXPECT_NE(why(in, mOut.id()).find("its target is GL_TEXTURE_2D_ARRAY"), std::string::npos) << why(in, mOut.id());
    EXPECT_NE(why(inputs({0, 0, 1}), layered.id()).find("outIrradiance (GL name"), std::string::npos);
    in = inputs({0, 0, 1});
    in.gbuffer[1] = mOut.id();
    EXPECT_NE(why(in, mOut.id()).find("FrameInputs::gbuffer[1] is outIrradiance"), std::string::npos)
        << why(in, mOut.id());
    in = inputs({0, 0, 1});
    in.rsm[0] = mOut.id();
    EXPECT_NE(why(in, mOut.id()).find("FrameInputs::rsm[0] is outIrradiance"), std::string::npos) << why(in, mOut.id());
    in = inputs({0, 0, 1});
    in.depth = 0;
    EXPECT_NE(why(in, mOut.id()).find("FrameInputs::depth is 0, but the host's surfaceDecodeGlsl reads slcDepth"),
              std::string::npos)
        << why(in, mOut.id());
    // Glossy receivers' L_s output: required, checked as E's is, and a texture of its own.
    s.glossyReceivers = true;
    auto whySpecular = [&](GLuint specular) -> std::string {
        try {
            mSlc->render(inputs({0, 0, 1}), s, mOut.id(), specular);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "";
    };
    slc::gl::Texture specular("specular output", GL_RGBA32F, 8, 8);
    EXPECT_EQ(whySpecular(specular.id()), "");
    EXPECT_NE(whySpecular(0).find("outSpecular is 0"), std::string::npos);
    EXPECT_NE(whySpecular(half.id()).find("outSpecular is RGBA16F"), std::string::npos);
    EXPECT_NE(whySpecular(small.id()).find("outSpecular is 4x8, smaller than FrameInputs::size"), std::string::npos);
    EXPECT_NE(whySpecular(mOut.id()).find("L_s needs a texture of its own"), std::string::npos);
    s.glossyReceivers = false;
    EXPECT_EQ(whySpecular(987654u), "") << "without glossy receivers outSpecular is ignored";
}

// A mistake in the host's decode function surfaced only at the first render(), without naming it.
TEST_F(SlcGLTest, AMistakeInTheDecodeFunctionFailsAtCreationNamingIt) {
    slc::ContextDesc desc;
    desc.getProcAddress = context().procAddress();
    desc.surfaceDecodeGlsl =
        "SlcSurface slcDecodeSurface(ivec2 pixel) {\n    SlcSurface s = slcDefaultSurface();\n"
        "    s.valid = texelFetch(slcDepth, pixel, 0).r < 1.0\n    return s;\n}\n";  // no ';'
    desc.surfaceDecodeName = "my_gbuffer_decode.glsl";
    try {
        slc::Context::create(desc);
        FAIL() << "a decode function that does not compile was accepted";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("my_gbuffer_decode.glsl"), std::string::npos) << what;
        EXPECT_NE(what.find("slc/host_surface_decode.glsl"), std::string::npos) << what;
    }
    forgetExpectedGlErrors();  // the driver also reported the compile error through KHR_debug
}

// The host's decode declared a storage block at the module's binding 0 and wrote it, without an error (it
// wrote over the VPLs); a sampler or a uniform of its own reads what nobody in a module program sets. Each is
// refused at creation, naming the declaration and the decode.
TEST_F(SlcGLTest, ADecodeThatDeclaresResourcesOfItsOwnIsRefusedNamingThem) {
    const std::pair<const char*, const char*> declarations[] = {
        {"layout(std430, binding = 0) buffer HostData { uint hostCount; };\n", "atomicAdd(hostCount, 1u);"},
        {"layout(binding = 3) uniform sampler2D hostNormals;\n", "s.normal = texelFetch(hostNormals, pixel, 0).xyz;"},
        {"uniform float hostScale;\n", "s.position *= hostScale;"},
        {"layout(rgba32f, binding = 0) uniform image2D hostImage;\n", "imageStore(hostImage, pixel, vec4(1.0));"}};
    const char* names[] = {"HostData", "hostNormals", "hostScale", "hostImage"};
    for (std::size_t i = 0; i < std::size(declarations); ++i) {
        const std::string decode =
            std::string(declarations[i].first) +
            "SlcSurface slcDecodeSurface(ivec2 pixel) {\n    SlcSurface s = slcDefaultSurface();\n"
            "    float d = texelFetch(slcDepth, pixel, 0).r;\n    s.valid = d < 1.0;\n"
            "    s.position = slcReconstructPosition(pixel, d);\n    s.normal = vec3(0.0, 0.0, 1.0);\n    " +
            declarations[i].second + "\n    return s;\n}\n";
        slc::ContextDesc desc;
        desc.getProcAddress = context().procAddress();
        desc.surfaceDecodeGlsl = decode.c_str();
        desc.surfaceDecodeName = "my_gbuffer_decode.glsl";
        try {
            slc::Context::create(desc);
            ADD_FAILURE() << names[i] << ": a decode with a resource of its own was accepted";
        } catch (const std::runtime_error& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(std::string("'") + names[i] + "'"), std::string::npos) << what;
            EXPECT_NE(what.find("my_gbuffer_decode.glsl"), std::string::npos) << what;
        }
    }
}

// A decode that never returns made the compiler drop the rest of every program that includes it: creation
// succeeded and the first frame failed with "no active uniform 'windowFirst'", which blamed the module.
TEST_F(SlcGLTest, ADecodeThatNeverReturnsIsRefusedAtCreationNamingIt) {
    slc::ContextDesc desc;
    desc.getProcAddress = context().procAddress();
    desc.surfaceDecodeGlsl =
        "SlcSurface slcDecodeSurface(ivec2 pixel) {\n    SlcSurface s = slcDefaultSurface();\n"
        "    float d = texelFetch(slcDepth, pixel, 0).r;\n    for (;;) d += 1.0;\n    return s;\n}\n";
    desc.surfaceDecodeName = "my_gbuffer_decode.glsl";
    try {
        slc::Context::create(desc);
        FAIL() << "a decode that never returns was accepted";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("my_gbuffer_decode.glsl does not return"), std::string::npos) << what;
    }
}

// A host's own RSM layout through ContextDesc::rsmDecodeGlsl: two textures (position + roughness, and
// normal + metallic; flux and base colour from a uniform grey) read the same texels as the standard four
// give the same VPLs and E, bit for bit, for every method.
TEST_F(SlcGLTest, AHostRsmLayoutThroughTheDecodeHookGivesTheStandardLayoutsImage) {
    lookDownZ();
    makeGbuffer(16, [&](int, int) { return windowDepthOf(4.0f); });  // the plane z = 0, seen from z = 4
    std::vector<RsmTexel> texels = slctest::randomRsmTexels(21, 64);
    for (RsmTexel& t : texels) {  // what the packed layout can hold: flux and base fixed, specular 1
        t.flux = glm::vec3(0.25f);
        t.base = glm::vec3(0.5f);
        t.specular = 1.0f;
    }
    makeRsm(8, texels);
    std::vector<float> packed[2];
    for (const RsmTexel& t : texels) {
        packed[0].insert(packed[0].end(), {t.position.x, t.position.y, t.position.z, t.roughness});
        packed[1].insert(packed[1].end(), {t.normal.x, t.normal.y, t.normal.z, t.metallic});
    }
    slc::gl::Texture hostRsm[2];
    for (int i = 0; i < 2; ++i) {
        hostRsm[i] = slc::gl::Texture("host rsm " + std::to_string(i), GL_RGBA32F, 8, 8);
        glTextureSubImage2D(hostRsm[i].id(), 0, 0, 0, 8, 8, GL_RGBA, GL_FLOAT, packed[i].data());
    }
    slc::ContextDesc desc;
    desc.getProcAddress = context().procAddress();
    desc.surfaceDecodeGlsl = kDecode;
    desc.rsmDecodeGlsl = R"(
SlcRsmTexel slcDecodeRsm(ivec2 texel) {
    SlcRsmTexel t = slcDefaultRsmTexel();
    vec4 a = texelFetch(slcRsm0, texel, 0), b = texelFetch(slcRsm1, texel, 0);
    t.surface = true;
    t.position = a.xyz;
    t.roughness = a.w;
    t.normal = b.xyz;
    t.metallic = b.w;
    t.flux = vec3(0.25);
    t.baseColor = vec3(0.5);
    return t;
})";
    const std::unique_ptr<slc::Context> host = slc::Context::create(desc);
    slc::Settings s;
    s.vplSites = 64;
    s.interleave = 2;
    const slc::FrameInputs standard = inputs({0, 0, 1});
    slc::FrameInputs own = standard;
    own.rsm[0] = hostRsm[0].id();
    own.rsm[1] = hostRsm[1].id();
    own.rsm[2] = own.rsm[3] = 0;  // unused by the host's layout
    for (slc::Method method : slc::allValues<slc::Method>()) {
        s.method = method;
        mSlc->render(standard, s, mOut.id());
        const std::vector<glm::vec4> expected = readOut();
        host->render(own, s, mOut.id());
        const std::vector<glm::vec4> got = readOut();
        ASSERT_EQ(got.size(), expected.size());
        double sum = 0.0;
        for (std::size_t i = 0; i < got.size(); ++i) {
            ASSERT_EQ(got[i], expected[i]) << slc::toString(method) << " pixel " << i;
            sum += got[i].x;
        }
        EXPECT_GT(sum, 0.0) << slc::toString(method) << ": the texels light the plane";
    }
    // The standard layout stays checked: a missing texture there is an error naming the field.
    slc::FrameInputs missing = standard;
    missing.rsm[3] = 0;
    try {
        mSlc->render(missing, s, mOut.id());
        FAIL() << "a missing standard-layout RSM texture was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("FrameInputs::rsm[3] is 0"), std::string::npos) << e.what();
    }
}

// A mistake in the RSM decode fails at creation too, naming it.
TEST_F(SlcGLTest, AMistakeInTheRsmDecodeFailsAtCreationNamingIt) {
    slc::ContextDesc desc;
    desc.getProcAddress = context().procAddress();
    desc.surfaceDecodeGlsl = kDecode;
    desc.rsmDecodeGlsl = "SlcRsmTexel slcDecodeRsm(ivec2 texel) { return slcDefaultRsmTexl(); }\n";  // typo
    desc.rsmDecodeName = "my_shadow_map_decode.glsl";
    try {
        slc::Context::create(desc);
        FAIL() << "an RSM decode that does not compile was accepted";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("my_shadow_map_decode.glsl"), std::string::npos) << what;
        EXPECT_NE(what.find("slc/host_rsm_decode.glsl"), std::string::npos) << what;
    }
    forgetExpectedGlErrors();
}

// LightType::Point: ω_i of every VPL points at the light's position, as for a spot light at the same place
// (the module needs nothing else of a light), and a directional light's ω_i is against its direction.
TEST_F(SlcGLTest, PointLightVplsFaceTheLightsPosition) {
    makePlane(8);
    makeRsm(4, slctest::randomRsmTexels(9, 16));
    slc::Settings s;
    s.vplSites = 16;
    s.interleave = 1;
    slc::FrameInputs in = inputs({0, 0, 1});
    in.light.position = {0.3f, -0.2f, -0.5f};  // below the texels, which face -z
    std::map<slc::LightType, std::vector<glm::vec4>> images;
    for (slc::LightType type : slc::allValues<slc::LightType>()) {
        in.light.type = type;
        mSlc->render(in, s, mOut.id());
        images[type] = readOut();
        int checked = 0;
        for (const slc::Vpl& v : mSlc->dumpVpls()) {
            const glm::vec3 expected = type == slc::LightType::Directional
                                           ? -in.light.direction
                                           : glm::normalize(in.light.position - v.position);
            EXPECT_LT(glm::length(v.wi - expected), 1e-5f) << slc::toString(type);
            ++checked;
        }
        EXPECT_GT(checked, 0) << slc::toString(type);
    }
    EXPECT_EQ(std::memcmp(images[slc::LightType::Point].data(), images[slc::LightType::Spot].data(),
                          images[slc::LightType::Spot].size() * sizeof(glm::vec4)),
              0);
}

// Settings::freezeVpls keeps the VPLs while nothing they were made from changes (the viewer's "freeze
// culling"), and generates anew when the seed, δ or the slot layout (sites, K, VPL seed) changes.
TEST_F(SlcGLTest, FrozenVplsAreKeptUntilWhatMadeThemChanges) {
    makePlane(8);
    makeRsm(4, slctest::randomRsmTexels(4, 16));
    slc::Settings s;
    s.vplSites = 16;
    s.interleave = 1;
    s.freezeVpls = true;
    auto frozen = [&]() {
        mSlc->render(inputs({0, 0, 1}), s, mOut.id());
        const auto skipped = mSlc->stats().skippedPasses;
        return std::find(skipped.begin(), skipped.end(), "vpl_generation (frozen)") != skipped.end();
    };
    EXPECT_FALSE(frozen()) << "the first frame generates";
    const std::vector<glm::vec4> first = readOut();
    EXPECT_TRUE(frozen());
    EXPECT_EQ(std::memcmp(readOut().data(), first.data(), first.size() * sizeof(glm::vec4)), 0);
    s.seed = 1;
    EXPECT_FALSE(frozen()) << "a new seed";
    EXPECT_TRUE(frozen());
    s.delta = 0.5f;
    EXPECT_FALSE(frozen()) << "a new delta";
    s.vplSites = 8;
    EXPECT_FALSE(frozen()) << "a new slot layout";
    s.vplSeed = 3;
    EXPECT_FALSE(frozen()) << "a new VPL seed";
    EXPECT_TRUE(frozen());
    s.freezeVpls = false;
    EXPECT_FALSE(frozen());
}

// FrameInputs::rsmGeneration: equal and non-zero, the frame reuses the VPLs (the same image); 0, a new
// generation, a moved light or new settings regenerate them.
TEST_F(SlcGLTest, AnUnchangedRsmGenerationReusesTheVpls) {
    makePlane(8);
    makeRsm(4, slctest::randomRsmTexels(6, 16));
    slc::Settings s;
    s.vplSites = 16;
    s.interleave = 1;
    slc::FrameInputs in = inputs({0, 0, 1});
    auto reused = [&]() {
        mSlc->render(in, s, mOut.id());
        const auto skipped = mSlc->stats().skippedPasses;
        return std::find(skipped.begin(), skipped.end(), "vpl_generation (reused)") != skipped.end();
    };
    in.rsmGeneration = 7;
    EXPECT_FALSE(reused()) << "the first frame generates";
    const std::vector<glm::vec4> first = readOut();
    EXPECT_TRUE(reused());
    EXPECT_EQ(std::memcmp(readOut().data(), first.data(), first.size() * sizeof(glm::vec4)), 0);
    in.rsmGeneration = 8;
    EXPECT_FALSE(reused()) << "a new RSM generation";
    EXPECT_TRUE(reused());
    in.light.direction = glm::normalize(glm::vec3(0.1f, 0.0f, 1.0f));
    EXPECT_FALSE(reused()) << "the light moved";
    EXPECT_TRUE(reused());
    s.seed = 2;
    EXPECT_FALSE(reused()) << "a new seed";
    in.rsmGeneration = 0;
    EXPECT_FALSE(reused()) << "generation 0: unknown";
    EXPECT_FALSE(reused());
}

}  // namespace
