// `reference` and `nocull`: every pixel evaluates every live VPL of its interleave class
// (slc_shade_exhaustive.comp, one invocation per pixel). `reference` evaluates exactly (SLC_ROULETTE 0);
// `nocull` runs the roulette estimator without culling (SLC_ROULETTE 1), the image every culling method
// must reproduce bit for bit. No buffers of their own. With visibility a pixel's evaluations each cast a ray,
// so the frame is shaded in square regions of at most kEvaluationsPerDispatch evaluations, one dispatch and
// flush each, so that no single dispatch runs into a driver's watchdog (a pixel's whole sum stays in one
// invocation: the image is the one-dispatch image).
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

// Evaluations (VPL × pixel, each with a shadow ray) one dispatch makes at most with visibility: 2^26, about
// 70 ms of rays at a GPU's 10^9 rays a second, far from Windows' 2 s watchdog.
constexpr double kEvaluationsPerDispatch = double(1 << 26);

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
        frame.bindSurface();
        if (frame.settings.visibility != Visibility::Off) {
            const RegionShader& shader = mRegionShaders.get(frame.programs, desc);
            glUseProgram(shader.id);
            dispatchInRegions(frame, shader);
        } else {
            glUseProgram(frame.programs.get(desc).id());
            frame.dispatchOverPixels();
        }
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    }

private:
    // The frame in square regions of whole pixel groups, each at most kEvaluationsPerDispatch evaluations.
    struct RegionShader {
        explicit RegionShader(const gl::Program& p) : id(p.id()), regionOffset(p, "regionOffset") {}
        GLuint id;
        gl::Uniform<glm::ivec2> regionOffset;
    };
    static void dispatchInRegions(const FrameContext& frame, const RegionShader& shader) {
        const Settings& s = frame.settings;
        const int g = shared::SLC_PIXEL_GROUP;
        // A pixel evaluates its class's VPLs of both kinds; a glossy group's class sees (K / K_g)^2 more.
        const double perPixel = double(s.vplSites) / double(s.interleave * s.interleave) +
                                double(s.vplSites) / double(s.glossyInterleave * s.glossyInterleave);
        const int groups = std::max(1, int(std::sqrt(kEvaluationsPerDispatch / std::max(perPixel, 1.0))) / g);
        const int side = groups * g;
        const glm::ivec2 size = frame.inputs.size;
        for (int y = 0; y < size.y; y += side)
            for (int x = 0; x < size.x; x += side) {
                shader.regionOffset.set(glm::ivec2(x, y));
                glDispatchCompute(groupsFor(std::size_t(std::min(side, size.x - x)), g),
                                  groupsFor(std::size_t(std::min(side, size.y - y)), g), 1);
                glFlush();
            }
    }

    bool mRoulette;
    ShaderCache<RegionShader> mRegionShaders;  // the programs with visibility (their region uniform)
};

}  // namespace

std::unique_ptr<Technique> makeNoCullTechnique(const TechniqueEnv&) {
    return std::make_unique<ExhaustiveTechnique>(true);
}
std::unique_ptr<Technique> makeReferenceTechnique(const TechniqueEnv&) {
    return std::make_unique<ExhaustiveTechnique>(false);
}

}  // namespace slc::detail
