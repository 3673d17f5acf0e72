// `reference` and `nocull`: every pixel evaluates every live VPL of its interleave class
// (slc_shade_exhaustive.comp, one invocation per pixel). `reference` evaluates exactly (SLC_ROULETTE 0);
// `nocull` runs the roulette estimator without culling (SLC_ROULETTE 1), the image every culling method
// must reproduce bit for bit. No buffers of their own.
#include "technique.h"

#include "vpl_buffers.h"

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
            out.push_back(
                withVisibility(exhaustiveProgram(mRoulette, false, false, glossyReceivers), Visibility::Exact));
        }
        return out;
    }

    void shade(FrameContext& frame, const FrameOutputs& out) override {
        frame.vpls.bind();
        out.bindImages();
        const bool pixelTests = mRoulette && frame.settings.pixelTests;
        glUseProgram(frame.programs
                         .get(withVisibility(exhaustiveProgram(mRoulette, frame.settings.counters, pixelTests,
                                                               out.has(Output::Specular)),
                                             frame.settings.visibility))
                         .id());
        frame.bindSurface();
        frame.dispatchOverPixels();
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    }

private:
    bool mRoulette;
};

}  // namespace

std::unique_ptr<Technique> makeNoCullTechnique(const TechniqueEnv&) {
    return std::make_unique<ExhaustiveTechnique>(true);
}
std::unique_ptr<Technique> makeReferenceTechnique(const TechniqueEnv&) {
    return std::make_unique<ExhaustiveTechnique>(false);
}

}  // namespace slc::detail
