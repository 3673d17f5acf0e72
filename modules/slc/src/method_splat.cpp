// `splat` (Dachsbacher & Stamminger 2006): per class, the back faces of its VPLs' proxies drawn into
// layer k of a K²-layer sub-image array with additive blending (layers, not viewports: llvmpipe has 16),
// each fragment evaluating its VPL at its receiver; a merge pass re-interleaves the layers into E.
//
//   per class k, per kind: proxies (instanced, slc_proxy.vert + slc_splat.frag) ─► subImages[k] (RGBA32F, blend +)
//   subImages ─► slc_merge.comp ─► E
//
// Buffers of its own: the sub-image array, ceil(W/K) × ceil(H/K) × K² RGBA32F (one frame's worth of E; a
// second one for L_s with glossy receivers), and an attachment-less framebuffer whose layer attachments
// change per class.
#include "technique.h"

#include "proxy_mesh.h"
#include "vpl_buffers.h"

namespace slc::detail {

namespace {

ProgramDesc splatProgram(bool counters, bool pixelTests, bool glossyReceivers) {
    return ProgramDesc::rasterStages("slc/raster/slc_proxy.vert", "slc/raster/slc_splat.frag", "splat")
        .define("SLC_COUNTERS", counters)
        .define("SLC_PIXEL_TESTS", pixelTests)
        .define("SLC_SCREEN_QUAD", 1)
        .define("SLC_GLOSSY_RECEIVERS", glossyReceivers);
}
ProgramDesc mergeProgram(bool counters, bool glossyReceivers) {
    return ProgramDesc::computeStage("slc/raster/slc_merge.comp", "merge sub-images")
        .define("SLC_COUNTERS", counters)
        .define("SLC_GLOSSY_RECEIVERS", glossyReceivers);
}

struct SplatShader {
    explicit SplatShader(const gl::Program& p)
        : id(p.id()), proxy(p), classOffset(p, "classOffset"), proxyRadius(p, "proxyRadius") {}
    GLuint id;
    ProxyUniforms proxy;
    gl::Uniform<glm::ivec2> classOffset;
    gl::Uniform<float> proxyRadius;
};

class SplatTechnique final : public Technique {
public:
    std::vector<ProgramDesc> programs() const override {
        std::vector<ProgramDesc> out;
        for (bool glossyReceivers : {false, true})
            for (const ProgramDesc& desc :
                 {splatProgram(false, false, glossyReceivers), splatProgram(true, false, glossyReceivers),
                  splatProgram(true, true, glossyReceivers), mergeProgram(false, glossyReceivers),
                  mergeProgram(true, glossyReceivers),
                  withVisibility(splatProgram(false, false, glossyReceivers),
                                 glossyReceivers ? Visibility::Rays : Visibility::Exact)})
                out.push_back(desc);
        return out;
    }

    void shade(FrameContext& frame, const FrameOutputs& out) override {
        const Settings& s = frame.settings;
        const int k = s.interleave, classes = k * k;
        const glm::ivec2 size = frame.inputs.size;
        const glm::ivec2 sub((size.x + k - 1) / k, (size.y + k - 1) / k);
        if (mSubImages.width() != sub.x || mSubImages.height() != sub.y || mLayers != classes) {
            mSubImages = gl::Texture(frame.name("splat sub-images"), GL_RGBA32F, sub.x, sub.y, classes);
            mSpecularSubImages = gl::Texture();
            mLayers = classes;
        }
        const bool specular = out.has(Output::Specular);
        if (specular && mSpecularSubImages.id() == 0)
            mSpecularSubImages =
                gl::Texture(frame.name("splat specular sub-images"), GL_RGBA32F, sub.x, sub.y, classes);
        // One round of class layers per target: both kinds into the outputs, or with split kinds the
        // diffuse VPLs into the outputs and the glossy ones into the glossy parts.
        const std::uint32_t kindsPerRound = out.split() ? 1u : shared::SLC_KIND_COUNT;
        for (std::uint32_t firstKind = 0; firstKind < shared::SLC_KIND_COUNT; firstKind += kindsPerRound) {
            splatRound(frame, out.forKind(firstKind), firstKind, firstKind + kindsPerRound, specular);
        }
    }

private:
    // Kinds [firstKind, endKind) blended into the class layers, then re-interleaved into `target`.
    void splatRound(FrameContext& frame, const FrameOutputs& target, std::uint32_t firstKind, std::uint32_t endKind,
                    bool specular) {
        const Settings& s = frame.settings;
        const int k = s.interleave, classes = k * k;
        const glm::ivec2 size = frame.inputs.size;
        const glm::ivec2 sub = glm::ivec2(mSubImages.width(), mSubImages.height());
        {
            gl::PassTimer::Scope pass(frame.timer, "cull_shade.splat");
            frame.vpls.bind();
            const SplatShader& shader = mSplat.get(
                frame.programs, withVisibility(splatProgram(s.counters, s.pixelTests, specular), s.visibility));
            glUseProgram(shader.id);
            frame.bindSurface();
            shader.proxy.bound.set(boundMode(s.bound));
            shader.proxy.chunkStart.set(0u);
            shader.proxyRadius.set(frame.proxy.circumradius());
            const ProxyMesh::Pass proxies(frame.proxy, frame.name("splat target"), sub);
            const GLuint fbo = proxies.framebuffer();
            glEnable(GL_CULL_FACE);
            glCullFace(GL_FRONT);
            glFrontFace(GL_CCW);
            glEnable(GL_BLEND);
            glBlendEquation(GL_FUNC_ADD);
            glBlendFunc(GL_ONE, GL_ONE);
            const float zero[4] = {0, 0, 0, 0};
            for (int c = 0; c < classes; ++c) {
                glNamedFramebufferTextureLayer(fbo, GL_COLOR_ATTACHMENT0, mSubImages.id(), 0, c);
                if (specular) {
                    // L_s blends into attachment 1 in the same primitive order: nocull's sums again.
                    glNamedFramebufferTextureLayer(fbo, GL_COLOR_ATTACHMENT1, mSpecularSubImages.id(), 0, c);
                    const GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
                    glNamedFramebufferDrawBuffers(fbo, 2, both);
                    glClearNamedFramebufferfv(fbo, GL_COLOR, 1, zero);
                } else {
                    glNamedFramebufferDrawBuffer(fbo, GL_COLOR_ATTACHMENT0);
                }
                glClearNamedFramebufferfv(fbo, GL_COLOR, 0, zero);
                shader.proxy.classProj.set(classProjection(frame.inputs.proj, size, k, c % k, c / k, sub, 1));
                shader.classOffset.set({c % k, c / k});
                shader.proxy.classIndex.set(GLuint(c));
                for (std::uint32_t kind = firstKind; kind < endKind; ++kind) {
                    if (!frame.shadesKind(kind)) continue;
                    const ClassSlots& slots = frame.vpls.slots(kind)[std::size_t(c)];
                    shader.proxy.kind.set(kind);
                    shader.proxy.vplBase.set(slots.first);
                    proxies.draw(GLsizei(slots.count), ProxyMesh::Pass::Quad::With);
                }
            }
            glDisable(GL_BLEND);
            glDisable(GL_CULL_FACE);
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
        }
        gl::PassTimer::Scope pass(frame.timer, "cull_shade.merge");
        glUseProgram(frame.programs.get(mergeProgram(s.counters, specular)).id());
        frame.bindSurface();
        glBindTextureUnit(shared::SLC_UNIT_PASS_INPUT, mSubImages.id());
        if (specular) glBindTextureUnit(shared::SLC_UNIT_SPECULAR_INPUT, mSpecularSubImages.id());
        target.bindImages();
        frame.dispatchOverPixels();
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_SHADER_STORAGE_BARRIER_BIT);
    }

private:
    ShaderCache<SplatShader> mSplat;
    gl::Texture mSubImages, mSpecularSubImages;  // the second only with glossy receivers
    int mLayers = 0;
};

}  // namespace

std::unique_ptr<Technique> makeSplatTechnique(const TechniqueEnv&) { return std::make_unique<SplatTechnique>(); }

}  // namespace slc::detail
