// `reference` and `nocull`: every pixel evaluates every live VPL of its interleave class
// (slc_shade_exhaustive.comp, one invocation per pixel). `reference` evaluates exactly (SLC_ROULETTE 0);
// `nocull` runs the roulette estimator without culling (SLC_ROULETTE 1), the image every culling method
// must reproduce bit for bit. No buffers of their own but, with visibility, the resumable pass's progress:
// every evaluation then walks the BVH, so a dispatch does a bounded piece of each pixel's sum and the next
// one carries on (slc_shade_exhaustive.comp), which keeps both llvmpipe's loop limit and a GPU watchdog out
// of reach; the sums are the one-loop sums bit for bit.
#include "technique.h"

#include "vpl_buffers.h"

#include <algorithm>
#include <cmath>

namespace slc::detail {

namespace {

ProgramDesc exhaustiveProgram(bool roulette, bool counters, bool pixelTests, bool glossyReceivers) {
    return ProgramDesc::computeStage("slc/slc_shade_exhaustive.comp", roulette ? "nocull" : "reference")
        .define("SLC_ROULETTE", roulette)
        .define("SLC_COUNTERS", counters)
        .define("SLC_PIXEL_TESTS", pixelTests)
        .define("SLC_GLOSSY_RECEIVERS", glossyReceivers);
}

class ExhaustiveTechnique final : public Technique {
public:
    explicit ExhaustiveTechnique(bool roulette) : mRoulette(roulette) {}

    std::vector<ProgramDesc> programs() const override {
        std::vector<ProgramDesc> out;
        for (bool glossyReceivers : {false, true}) {
            out.push_back(exhaustiveProgram(mRoulette, false, false, glossyReceivers));
            out.push_back(exhaustiveProgram(mRoulette, true, false, glossyReceivers));
            if (mRoulette)
                out.push_back(
                    exhaustiveProgram(true, true, true, glossyReceivers));  // reference never runs the pixel tests
            out.push_back(withVisibility(exhaustiveProgram(mRoulette, false, false, glossyReceivers),
                                         glossyReceivers ? Visibility::Rays : Visibility::Exact));
        }
        return out;
    }

    void shade(FrameContext& frame, const FrameOutputs& out) override {
        frame.vpls.bind();
        out.bindImages();
        const bool pixelTests = mRoulette && frame.settings.pixelTests;
        const ProgramDesc desc =
            withVisibility(exhaustiveProgram(mRoulette, frame.settings.counters, pixelTests, out.has(Output::Specular)),
                           frame.settings.visibility);
        glUseProgram(frame.programs.get(desc).id());
        frame.bindSurface();
        if (frame.settings.visibility != Visibility::Off) {
            dispatchResumed(frame);
        } else {
            frame.dispatchOverPixels();
        }
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    }

private:
    // With visibility: dispatches until every pixel has finished its sums (slc_shade_exhaustive.comp's
    // resumable pass), each dispatch a bounded piece of every pixel's work; mProgress holds each pixel's
    // next evaluation and, after them, the pixels a dispatch left unfinished (read back after each).
    void dispatchResumed(const FrameContext& frame) {
        const std::size_t pixels = std::size_t(frame.inputs.size.x) * std::size_t(frame.inputs.size.y);
        const std::size_t bytes = (pixels + 1) * sizeof(std::uint32_t);
        if (mProgress.size() != bytes) mProgress = gl::Buffer(frame.name("exhaustive progress"), bytes);
        mProgress.clearToZero();
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(shared::SLC_BINDING_METHOD_OWN), mProgress.id());
        const std::uint32_t zero = 0;
        for (std::uint32_t left = 1; left != 0;) {
            mProgress.upload(&zero, sizeof(zero), pixels * sizeof(std::uint32_t));
            frame.dispatchOverPixels();
            glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                            GL_BUFFER_UPDATE_BARRIER_BIT);
            glGetNamedBufferSubData(mProgress.id(), GLintptr(pixels * sizeof(std::uint32_t)), sizeof(left), &left);
        }
    }

    bool mRoulette;
    gl::Buffer mProgress;  // visibility's resumable pass: per pixel the next evaluation, then the pixels left
};

}  // namespace

std::unique_ptr<Technique> makeNoCullTechnique(const TechniqueEnv&) {
    return std::make_unique<ExhaustiveTechnique>(true);
}
std::unique_ptr<Technique> makeReferenceTechnique(const TechniqueEnv&) {
    return std::make_unique<ExhaustiveTechnique>(false);
}

}  // namespace slc::detail
