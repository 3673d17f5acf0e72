// GL test of the module's state contract: render() gives the host every piece of state back. The host
// binds non-default state everywhere the module works (framebuffer, viewport, scissor, program, vertex
// array, enables, cull and blend state, polygon mode, colour mask, textures and mipmapping samplers on
// units 0–9, image unit 0, every storage binding the driver has, uniform binding 0); a snapshot taken here, independently of
// the module's own guard, must be equal after every method's frame, and E must be the image of a frame
// rendered from default state (a host sampler with a mipmap filter used to make the module's textures
// incomplete: E = 0 without an error).
#include "hand_built_inputs.h"

#include <slc/testing.h>

#include "technique.h"

#include <slc/shared.h>

#include <cstring>
#include <map>

namespace {

using slctest::HandBuiltGLTest;
using slctest::RsmTexel;
class HostStateGLTest : public HandBuiltGLTest {
protected:
    // A 24² wall 4 m away lit by 16 random RSM texels, and the settings of a small frame over it.
    slc::Settings smallFrame() {
        lookDownZ();
        makeGbuffer(24, [&](int, int) { return windowDepthOf(4.0f); });
        makeRsm(4, slctest::randomRsmTexels(3, 16));
        slc::Settings s;
        s.vplSites = 16;
        s.interleave = 2;
        s.tile = 4;
        s.delta = 0.02f;
        s.filter = false;
        // Visibility's occluder: a quad between the VPLs (z in [0.2, 1.2]) and the wall (z = 0) over its
        // left half, in a buffer of the test's (FrameInputs::geometry, read only with visibility on).
        const glm::vec3 quad[6] = {{-1.5f, -1.5f, 0.1f}, {0.0f, -1.5f, 0.1f}, {0.0f, 1.5f, 0.1f},
                                   {-1.5f, -1.5f, 0.1f}, {0.0f, 1.5f, 0.1f},  {-1.5f, 1.5f, 0.1f}};
        mOccluder = slc::gl::Buffer("test occluder", sizeof(quad), quad, 0);
        return s;
    }
    // The frame's inputs, with the occluder as geometry.
    slc::FrameInputs frameInputs() const {
        slc::FrameInputs in = inputs({0.1f, 0.2f, 1.0f});
        slc::GeometryMesh mesh;
        mesh.positions = mOccluder.id();
        mesh.vertexCount = 6;
        in.geometry.meshes = {mesh};
        in.geometry.version = 1;
        return in;
    }
    slc::gl::Buffer mOccluder;
    // E of each method from the default state (each lit, or a comparison with it would prove nothing).
    std::map<slc::Method, std::vector<glm::vec4>> cleanImages(slc::Settings s) {
        std::map<slc::Method, std::vector<glm::vec4>> clean;
        for (slc::Method method : slc::allValues<slc::Method>()) {
            s.method = method;
            mSlc->render(frameInputs(), s, mOut.id());
            clean[method] = readOut();
            int lit = 0;
            for (const glm::vec4& e : clean[method]) lit += e.x > 0.0f ? 1 : 0;
            EXPECT_GT(lit, 0) << slc::toString(method) << ": nothing lit, the image comparison would be empty";
        }
        return clean;
    }
};

// Every shader-storage binding point of the driver: the module's guard saves those it uses, and a binding
// it starts to use without saving shows up here (bindings 9 and 10 once did).
GLuint storageBindings() {
    GLint n = 0;
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &n);
    return GLuint(n);
}

// Everything the contract in slc.h names, read back with plain glGet calls.
std::vector<GLint64> snapshot() {
    std::vector<GLint64> out;
    auto ints = [&](GLenum name, int count) {
        GLint v[4] = {};
        glGetIntegerv(name, v);
        out.insert(out.end(), v, v + count);
    };
    for (GLenum name :
         {GL_DRAW_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER_BINDING, GL_CURRENT_PROGRAM, GL_VERTEX_ARRAY_BINDING,
          GL_ELEMENT_ARRAY_BUFFER_BINDING, GL_ARRAY_BUFFER_BINDING, GL_ACTIVE_TEXTURE, GL_CULL_FACE_MODE, GL_FRONT_FACE,
          GL_BLEND_EQUATION_RGB, GL_BLEND_EQUATION_ALPHA, GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA,
          GL_BLEND_DST_ALPHA, GL_DEPTH_FUNC, GL_SHADER_STORAGE_BUFFER_BINDING, GL_UNIFORM_BUFFER_BINDING})
        ints(name, 1);
    ints(GL_VIEWPORT, 4);
    ints(GL_SCISSOR_BOX, 4);
    ints(GL_POLYGON_MODE, 2);
    for (GLenum cap : {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST, GL_DEPTH_CLAMP,
                       GL_RASTERIZER_DISCARD})
        out.push_back(glIsEnabled(cap));
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    out.insert(out.end(), mask, mask + 4);
    GLint active = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (GLuint unit = 0; unit < GLuint(slc::shared::SLC_UNITS); ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        ints(GL_TEXTURE_BINDING_2D, 1);
        ints(GL_TEXTURE_BINDING_2D_ARRAY, 1);
        ints(GL_TEXTURE_BINDING_BUFFER, 1);
        ints(GL_SAMPLER_BINDING, 1);
    }
    glActiveTexture(GLenum(active));
    for (GLenum name : {GL_IMAGE_BINDING_NAME, GL_IMAGE_BINDING_LEVEL, GL_IMAGE_BINDING_LAYERED,
                        GL_IMAGE_BINDING_ACCESS, GL_IMAGE_BINDING_FORMAT})
        for (GLuint image = 0; image < GLuint(slc::shared::SLC_IMAGES); ++image) {
            GLint v = 0;
            glGetIntegeri_v(name, image, &v);
            out.push_back(v);
        }
    auto indexed = [&](GLenum binding, GLenum start, GLenum size, GLuint index) {
        GLint name = 0;
        GLint64 offset = 0, bytes = 0;
        glGetIntegeri_v(binding, index, &name);
        glGetInteger64i_v(start, index, &offset);
        glGetInteger64i_v(size, index, &bytes);
        out.insert(out.end(), {GLint64(name), offset, bytes});
    };
    for (GLuint i = 0; i < storageBindings(); ++i)
        indexed(GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_START, GL_SHADER_STORAGE_BUFFER_SIZE, i);
    indexed(GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE,
            GLuint(slc::shared::SLC_BINDING_FRAME));
    return out;
}

TEST_F(HostStateGLTest, EveryMethodGivesTheHostItsStateBack) {
    slc::Settings s = smallFrame();
    // E of each method from default state.
    const std::map<slc::Method, std::vector<glm::vec4>> clean = cleanImages(s);
    slc::Settings importance = s;
    importance.siteSampling = slc::SiteSampling::Importance;
    const std::map<slc::Method, std::vector<glm::vec4>> cleanImportance = cleanImages(importance);
    EXPECT_NE(std::memcmp(cleanImportance.at(slc::Method::NoCull).data(), clean.at(slc::Method::NoCull).data(),
                          clean.at(slc::Method::NoCull).size() * sizeof(glm::vec4)),
              0)
        << "importance sampling moved no site: its variant would bind nothing new";
    slc::Settings visible = s;
    visible.visibility = slc::Visibility::Exact;
    const std::map<slc::Method, std::vector<glm::vec4>> cleanVisible = cleanImages(visible);
    EXPECT_NE(std::memcmp(cleanVisible.at(slc::Method::NoCull).data(), clean.at(slc::Method::NoCull).data(),
                          clean.at(slc::Method::NoCull).size() * sizeof(glm::vec4)),
              0)
        << "the occluder shadows nothing: the visibility variant would bind nothing new";

    // The host's state: its own objects everywhere, and nothing at a default.
    slc::gl::Texture hostTexture("host texture", GL_RGBA8, 4, 4, 0, 3), hostColor("host colour", GL_RGBA8, 8, 8);
    slc::gl::Texture hostArray("host array", GL_RGBA8, 4, 4, 2);
    slc::gl::Framebuffer hostFbo("host framebuffer", {hostColor.id()}, 0);
    slc::gl::Buffer hostBuffer("host buffer", 4096), hostIndices("host indices", 64);
    slc::gl::BufferTexture hostTexels("host texels", GL_RGBA32UI, hostBuffer);
    slc::gl::VertexArray hostVao("host vertex array");
    glVertexArrayElementBuffer(hostVao.id(), hostIndices.id());
    GLuint sampler = 0;
    glCreateSamplers(1, &sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);  // the module's textures have 1 level
    slc::ShaderLibrary library = slctest::moduleLibrary();
    const slc::gl::Program& hostProgram =
        library.program(slc::ProgramDesc::computeStage("slc/slc_shade_exhaustive.comp", "host program"));
    glBindFramebuffer(GL_FRAMEBUFFER, hostFbo.id());
    glViewport(3, 5, 7, 2);
    glScissor(1, 2, 3, 4);
    glUseProgram(hostProgram.id());
    glBindVertexArray(hostVao.id());
    glBindBuffer(GL_ARRAY_BUFFER, hostBuffer.id());
    for (GLenum cap : {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST}) glEnable(cap);
    glDepthFunc(GL_LEQUAL);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_DST_ALPHA);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    for (GLuint unit = 0; unit < GLuint(slc::shared::SLC_UNITS); ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, hostTexture.id());
        glBindTexture(GL_TEXTURE_2D_ARRAY, hostArray.id());
        glBindTexture(GL_TEXTURE_BUFFER, hostTexels.id());
        glBindSampler(unit, sampler);
    }
    glActiveTexture(GL_TEXTURE3);
    for (GLuint image = 0; image < GLuint(slc::shared::SLC_IMAGES); ++image)
        glBindImageTexture(image, hostColor.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA8);
    ASSERT_GT(storageBindings(), GLuint(slc::shared::SLC_STORAGE_BINDINGS) - 1);
    slc::gl::Buffer hostStorage("host storage", 256 * std::size_t(storageBindings()));
    for (GLuint i = 0; i < storageBindings(); ++i)
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, i, hostStorage.id(), GLintptr(256 * i), 256);
    glBindBufferRange(GL_UNIFORM_BUFFER, GLuint(slc::shared::SLC_BINDING_FRAME), hostBuffer.id(), 512, 512);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, hostIndices.id());
    glBindBuffer(GL_UNIFORM_BUFFER, hostIndices.id());

    const std::vector<GLint64> before = snapshot();
    // Also with the VPL buffers in windows of 4 records (4 windows), which bind SLC_VPL_WINDOW_BINDING too,
    // and with glossy receivers, which bind SLC_IMAGE_SPECULAR (and splat SLC_UNIT_SPECULAR_INPUT).
    slc::gl::Texture specular("test specular", GL_RGBA32F, 24, 24);
    // Temporal accumulation (variant 3) binds the history's units and images: a first frame (the clean
    // image), then a filtered history and a kept frame of it whose light moved (reprojection, the gradient test, the blend and the
    // filter's accumulated permutation), then its stats (a read-back of the history). Importance-sampled
    // sites (variant 4) bind the site CDF's unit and image; visibility (variant 5) the BVH's units.
    for (int variant = 0; variant < 6; ++variant)
        for (slc::Method method : slc::allValues<slc::Method>()) {
            const std::uint32_t windowSites = variant == 1 ? 4u : 0u;
            const bool glossyReceivers = variant == 2, temporal = variant == 3, importanceSites = variant == 4,
                       visibility = variant == 5;
            const std::string what =
                std::string(slc::toString(method)) + (windowSites ? " with VPL windows" : "") +
                (glossyReceivers ? " with glossy receivers" : "") + (temporal ? " accumulating" : "") +
                (importanceSites ? " with importance-sampled sites" : "") + (visibility ? " with visibility" : "");
            slc::testing::setVplWindowSites(*mSlc, windowSites);
            s.method = method;
            s.glossyReceivers = glossyReceivers;
            s.temporal = temporal ? slc::Temporal::Accumulate : slc::Temporal::Off;
            s.siteSampling = importanceSites ? slc::SiteSampling::Importance : slc::SiteSampling::Strata;
            s.visibility = visibility ? slc::Visibility::Exact : slc::Visibility::Off;
            const std::vector<glm::vec4>& cleanImage = (importanceSites ? cleanImportance
                                                        : visibility    ? cleanVisible
                                                                        : clean)
                                                           .at(method);
            auto expectHostState = [&](const std::string& when) {
                const std::vector<GLint64> after = snapshot();
                ASSERT_EQ(after.size(), before.size());
                for (std::size_t i = 0; i < before.size(); ++i)
                    EXPECT_EQ(after[i], before[i]) << what << when << ": state entry " << i << " changed";
            };
            if (temporal) {
                slc::FrameInputs moved = frameInputs();
                moved.frameIndex = 0;
                mSlc->render(moved, s, mOut.id(), specular.id());
                const std::vector<glm::vec4> first = readOut();
                EXPECT_EQ(std::memcmp(first.data(), clean.at(method).data(), first.size() * sizeof(glm::vec4)), 0)
                    << what << ": the first accumulated frame is not the clean frame";
                // The filter's accumulated permutation: a filtered history (a filter toggle starts one),
                // then a kept frame of it whose light moved.
                slc::Settings filtered = s;
                filtered.filter = true;
                moved.frameIndex = 1;
                mSlc->render(moved, filtered, mOut.id(), specular.id());
                moved.frameIndex = 2;
                moved.light.position += glm::vec3(0.01f, 0.0f, 0.0f);
                moved.rsmGeneration += 1;
                mSlc->render(moved, filtered, mOut.id(), specular.id());
                expectHostState(", kept frame");
                EXPECT_TRUE(mSlc->stats().temporal.kept) << what;
                expectHostState(", stats");
                mSlc->render(frameInputs(), s, mOut.id(),
                             specular.id());  // frame index 0 again: a new history
            } else {
                mSlc->render(frameInputs(), s, mOut.id(), specular.id());
            }
            expectHostState("");
            // readOut uses DSA and leaves the state alone; the image is the clean frame's, bit for bit.
            const std::vector<glm::vec4> image = readOut();
            EXPECT_EQ(std::memcmp(image.data(), cleanImage.data(), image.size() * sizeof(glm::vec4)), 0)
                << what << ": the host's state changed the module's image";
        }
    glDeleteSamplers(1, &sampler);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    for (GLenum cap : {GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_STENCIL_TEST}) glDisable(cap);
}

// A hostile host: every fixed-function state that could change what a raster pass draws, set before
// render(): primitive restart at index 0 (it cut `splat`'s proxies: E mean 0.016 instead of 0.110), an XOR
// logic op (0.0011), the clip control of D3D (broke splat and clustered), sample coverage and mask,
// polygon offset, sRGB writes, program point size, dithering, smoothing, multisampling, clip distances,
// a depth range, the first vertex provoking, stencil and scissor tests that reject everything, rasterizer
// discard, a closed colour mask and depth mask. Every method's E must be the clean host's bit for bit,
// and every one of these states the host's again afterwards.
TEST_F(HostStateGLTest, AHostileHostsFixedFunctionStateChangesNoImage) {
    slc::Settings s = smallFrame();
    const std::map<slc::Method, std::vector<glm::vec4>> clean = cleanImages(s);

    const GLenum disables[] = {GL_PRIMITIVE_RESTART,
                               GL_PRIMITIVE_RESTART_FIXED_INDEX,
                               GL_COLOR_LOGIC_OP,
                               GL_SAMPLE_ALPHA_TO_COVERAGE,
                               GL_SAMPLE_ALPHA_TO_ONE,
                               GL_SAMPLE_COVERAGE,
                               GL_SAMPLE_MASK,
                               GL_SAMPLE_SHADING,
                               GL_POLYGON_OFFSET_FILL,
                               GL_POLYGON_OFFSET_LINE,
                               GL_POLYGON_OFFSET_POINT,
                               GL_FRAMEBUFFER_SRGB,
                               GL_PROGRAM_POINT_SIZE,
                               GL_LINE_SMOOTH,
                               GL_POLYGON_SMOOTH,
                               GL_CLIP_DISTANCE0,
                               GL_CLIP_DISTANCE0 + 3,
                               GL_CLIP_DISTANCE0 + 7,
                               GL_STENCIL_TEST,
                               GL_SCISSOR_TEST,
                               GL_RASTERIZER_DISCARD,
                               GL_DEPTH_TEST,
                               GL_BLEND};
    for (GLenum cap : disables) glEnable(cap);
    glPrimitiveRestartIndex(0);
    glLogicOp(GL_XOR);
    glSampleCoverage(0.25f, GL_TRUE);
    glSampleMaski(0, 0u);
    glMinSampleShading(1.0f);
    glPolygonOffset(50.0f, 50.0f);
    glClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
    glDepthRange(0.3, 0.6);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glStencilFunc(GL_NEVER, 1, 0xff);
    glScissor(0, 0, 1, 1);
    glDepthFunc(GL_NEVER);
    glDepthMask(GL_FALSE);
    glBlendFunc(GL_ZERO, GL_ZERO);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glPointSize(7.0f);
    auto hostState = [&] {
        std::vector<GLint64> out;
        for (GLenum cap : disables) out.push_back(glIsEnabled(cap));
        for (GLenum name :
             {GL_PRIMITIVE_RESTART_INDEX, GL_LOGIC_OP_MODE, GL_CLIP_ORIGIN, GL_CLIP_DEPTH_MODE, GL_PROVOKING_VERTEX,
              GL_STENCIL_FUNC, GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK, GL_BLEND_SRC_RGB}) {
            GLint v = 0;
            glGetIntegerv(name, &v);
            out.push_back(v);
        }
        GLfloat range[2] = {}, offset[2] = {};
        glGetFloatv(GL_DEPTH_RANGE, range);
        glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &offset[0]);
        glGetFloatv(GL_POLYGON_OFFSET_UNITS, &offset[1]);
        for (float v : {range[0], range[1], offset[0], offset[1]}) out.push_back(GLint64(v * 1000.0f));
        return out;
    };
    const std::vector<GLint64> before = hostState();
    for (slc::Method method : slc::allValues<slc::Method>()) {
        s.method = method;
        mSlc->render(inputs({0.1f, 0.2f, 1.0f}), s, mOut.id());
        EXPECT_EQ(hostState(), before) << slc::toString(method) << ": the host's state changed";
        // readOut reads with DSA, which none of these states touches.
        const std::vector<glm::vec4> image = readOut();
        double mean = 0.0, cleanMean = 0.0;
        for (std::size_t i = 0; i < image.size(); ++i) mean += image[i].x, cleanMean += clean.at(method)[i].x;
        EXPECT_EQ(std::memcmp(image.data(), clean.at(method).data(), image.size() * sizeof(glm::vec4)), 0)
            << slc::toString(method) << ": E mean " << mean / double(image.size()) << " against the clean host's "
            << cleanMean / double(image.size());
    }
    for (GLenum cap : disables) glDisable(cap);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glDepthRange(0.0, 1.0);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glBlendFunc(GL_ONE, GL_ZERO);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPointSize(1.0f);
}

}  // namespace
