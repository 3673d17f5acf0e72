// Temporal accumulation (Settings::temporal = Accumulate): each frame draws a fresh VPL set and joins a
// per-pixel history the context owns, one per output the frame writes and, with split kinds (outputs.h),
// one more per output for its glossy VPLs' part (docs/temporal.md).
//
//   this frame's output (unfiltered) ─┐
//   last history ─► slc_temporal_reproject.comp ─► reprojected ─► [slc_temporal_gradient.comp] ─► slc_temporal_blend.comp
//   last receivers ─┘   (per pixel: 4 taps at the        (rgb, n)   (light changed: per block,      (per pixel: the mean
//                        last frame's position, kept                 reject where the frame and       into the output
//                        where the receiver is the same)             history disagree)                and the history)
//                                                                                     ─► Filter (σ narrowing with n)
// Textures, W × H each (every one given back when accumulation stops or with the context):
//   history[2] per output   RGBA32F  rgb = mean of the unfiltered frames, a = frames n; ping-pong
//   reprojected per output  RGBA32F  the last history at this frame's receivers (a = n, 0 rejected, −1 none)
//   receivers[2]            RGBA32UI position bits and octahedral normal (slc_temporal.glsl); ping-pong
// 80 B per pixel for E, 48 B more with glossy receivers (L_s) and 48 B more per output with split kinds:
// for E, 1.1 MiB at 160 × 90 and 158 MiB at 1920 × 1080 (253 MiB with L_s), with split kinds 1.8 and 253 MiB.
//
// The history carries on from the frame numbered FrameInputs::frameIndex − 1 under the same estimator
// (sameEstimator) and frame size. A changed light or scene (rsmGeneration bumped or 0, another light)
// runs the gradient test (TemporalChange::Gradient) or drops the history (Reset). L_s depends on the view:
// its history is dropped whenever the camera moved.
#pragma once

#include "technique.h"

namespace slc::detail {

class TemporalAccumulation {
public:
    static std::vector<ProgramDesc> programs();
    // The textures' bytes per pixel for `images` accumulated images (outputs and glossy parts; the table above).
    static constexpr std::size_t bytesPerPixel(int images) {
        return kTexelBytes * (kReceiverCopies + std::size_t(images) * kTexturesPerOutput);
    }
    // An output's own image (with split kinds its diffuse VPLs' part) or its glossy VPLs' part.
    enum class Part { Output, GlossyPart, Count };

    // What this frame does with the history, decided before any pass from the resolved settings (seeds
    // not yet advanced) and the inputs; remembered for the next frame.
    struct Plan {
        bool keep = false;               // blend into the history (false: start one from this frame)
        bool gradient = false;           // the light or scene changed: run the gradient test before blending
        bool keepViewDependent = false;  // L_s's history too (the camera did not move)
        const char* reset = "";          // why the history was dropped (TemporalStats::reset)
    };
    Plan plan(const Settings& resolved, const FrameInputs& in);
    // The frames the history holds with this frame (1 when plan() started one), at most the cap: glossy
    // patch lobes shrink with it (SlcFrameUniforms::patchFrames).
    float frames() const { return mFrames; }
    // The frame block's temporal members (viewProj and previousViewProj also without accumulation).
    static void fillUniforms(shared::SlcFrameUniforms& u, const Settings& s, const FrameInputs& in);
    // After shading, before the filter: every output and glossy part there is joins its history.
    void accumulate(FrameContext& frame, const FrameOutputs& out, const Plan& plan);
    // The history an output's (or its glossy part's) filter reads n from (this frame's), 0 when it has none.
    GLuint history(Output output, Part part = Part::Output) const;
    // Gives every texture back (a frame without accumulation, or the context's end).
    void release();
    // An output's history after the last frame (debug::temporalHistory); empty when it has none.
    std::vector<glm::vec4> download(Output output) const;
    // The last frame's TemporalStats (reads back two textures: not for the hot path).
    TemporalStats stats(const Plan& plan) const;

private:
    static constexpr std::size_t kTexelBytes = 16;                             // RGBA32F and RGBA32UI
    static constexpr std::size_t kReceiverCopies = 2, kTexturesPerOutput = 3;  // history[2] + reprojected
    struct Channel {
        gl::Texture history[2], reprojected;
    };
    void ensure(glm::ivec2 size, const FrameOutputs& out, const std::string& label);
    std::size_t bytes() const;

    Channel mChannels[kOutputCount][int(Part::Count)];
    gl::Texture mReceivers[2];
    int mCurrent = 0;  // this frame's history and receivers: [mCurrent]; the last frame's: [1 − mCurrent]
    glm::ivec2 mSize{0, 0};
    // What the history was made under, compared by plan().
    bool mHasHistory = false;
    std::uint32_t mFrameIndex = 0;
    Settings mEstimator;
    VplKinds mSceneKinds = VplKinds::All;
    std::uint64_t mRsmGeneration = 0;
    std::uint64_t mGeometryVersion = 0;  // FrameInputs::geometry.version with visibility (else 0)
    LightDesc mLight;
    glm::mat4 mViewProj{0.0f};
    float mFrames = 1.0f;
};

}  // namespace slc::detail
