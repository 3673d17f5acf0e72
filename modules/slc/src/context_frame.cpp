// The steps of ContextImpl's frame (context_impl.h): the checks of its outputs and inputs, the VPLs it may
// reuse, the glossy parts, the frame block every method reads (the filter, the temporal pass and the
// technique fill their own members), and the stages vpl_generation, cull_shade (with visibility's timing
// aid) and filter.
#include "context_impl.h"

#include <algorithm>
#include <stdexcept>

namespace slc::detail {

void FrameContext::bindSurface() const {
    // Unused entries (0) are skipped: glBindTextureUnit(unit, 0) would unbind every target of the unit.
    for (GLuint i = 0; i < 4; ++i)
        if (inputs.gbuffer[i]) glBindTextureUnit(GLuint(shared::SLC_UNIT_GBUFFER0) + i, inputs.gbuffer[i]);
    if (inputs.depth) glBindTextureUnit(GLuint(shared::SLC_UNIT_DEPTH), inputs.depth);
}

void FrameContext::dispatchOverPixels() const {
    const int group = shared::SLC_PIXEL_GROUP;
    glDispatchCompute(groupsFor(std::size_t(inputs.size.x), group), groupsFor(std::size_t(inputs.size.y), group), 1);
}

bool splitsKinds(const Settings& resolved) {
    return resolved.filter && resolved.glossyInterleave < resolved.interleave;
}

namespace {

// The members of the block at SLC_BINDING_FRAME that every method reads; the filter and the technique fill
// their own (Filter::fillUniforms, Technique::fillUniforms).
shared::SlcFrameUniforms frameUniforms(const Settings& s, const FrameInputs& in, const VplBuffers& vpls) {
    shared::SlcFrameUniforms u{};
    u.view = in.view;
    u.inverseProj = glm::inverse(in.proj);
    u.inverseViewProj = glm::inverse(in.proj * in.view);
    u.lightPosition = glm::vec4(in.light.position, 1.0f);
    u.lightDirection = glm::vec4(in.light.direction, 0.0f);
    u.viewPosition = glm::inverse(in.view)[3];
    u.size = in.size;
    u.siteGrid = siteGrid(s.vplSites);
    // Tiles per class sub-image: the sub-image is ceil(size / K) pixels, cut into T × T tiles.
    const int kt = s.interleave * s.tile;
    u.tileGrid = {(in.size.x + kt - 1) / kt, (in.size.y + kt - 1) / kt};
    u.interleave = s.interleave;
    u.glossyInterleave = s.glossyInterleave;
    u.tile = s.tile;
    u.lightType = int(in.light.type);
    u.rsmWidth = in.rsmSize.x;
    u.rsmHeight = in.rsmSize.y;
    u.delta = s.delta;
    u.minDistance2 = std::max(shared::SLC_MIN_DISTANCE2, s.minDistance * s.minDistance);
    u.seed = s.seed;
    u.vplSeed = s.vplSeed;
    u.siteCount = std::uint32_t(s.vplSites);
    u.classCount = std::uint32_t(s.interleave * s.interleave);
    u.glossyGenerated = vpls.glossyGenerated() ? 1u : 0u;
    u.shadeDiffuse = includesDiffuse(s.kinds) ? 1u : 0u;
    u.shadeGlossy = vpls.glossyGenerated() && includesGlossy(s.kinds) ? 1u : 0u;
    u.classWords = vpls.classWords();
    u.vplWindowShift = vpls.windowShift();
    return u;
}

}  // namespace

// The outputs these settings write, and none other (an output they do not write is ignored), after the
// settings', inputs' and textures' checks: each refusal names what is wrong.
FrameOutputs ContextImpl::checkedOutputs(const FrameInputs& in, const Settings& requested,
                                         const Outputs& outputs) const {
    if (std::string why = validate(requested); !why.empty()) throw std::invalid_argument(why);
    if (std::string why = validate(in); !why.empty()) throw std::invalid_argument(why);
    FrameOutputs out;
    for (const OutputChannel& c : outputChannels()) {
        if (!c.written(requested)) continue;
        if (outputs[c.output] == 0)
            throw std::invalid_argument(std::string(c.field) + " is 0" +
                                        (c.writtenWhen ? std::string(" while ") + c.writtenWhen : std::string()) +
                                        ": " + c.quantity + " needs an RGBA32F output");
        out.textures[c.output] = outputs[c.output];
    }
    if (std::string why = checkTextures(in, out, mStandardRsm); !why.empty()) throw std::invalid_argument(why);
    for (int i = 0; i < kSurfaceSlots; ++i)
        if (mDecodeReads[i] && (i < 4 ? in.gbuffer[i] : in.depth) == 0)
            throw std::invalid_argument(surfaceField(i) + " is 0, but the host's " + mSurfaceDecodeName + " reads " +
                                        surfaceSampler(i) + ": pass the texture it reads");
    return out;
}

// Visibility's BVH, rebuilt when the geometry's version changed (it checks the host's buffers).
void ContextImpl::prepareVisibility(const Settings& resolved, const FrameInputs& in) {
    if (resolved.visibility == Visibility::Off) {
        mBvh.release();
        return;
    }
    if (std::string why = checkOcclusionInputs(in.occlusion, mHookReadsData, mHookReadsTextures, mOcclusionName);
        !why.empty())
        throw std::invalid_argument(why);
    mBvh.prepare(in.geometry, mEnv.label);
}

ContextImpl::VplReuse ContextImpl::planVpls(const Settings& s, const FrameInputs& in, float patchFrames) {
    VplReuse r;
    r.key = {s.seed,      s.delta,       includesGlossy(in.sceneVplKinds), scalesRangesByReceivers(s), s.glossyVpls,
             patchFrames, s.siteSampling};
    const bool layoutChanged = mVpls.ensure(s, r.key.glossy, in.size, mEnv.label);
    mProgramCache.setVplWindowed(mVpls.windowed());
    mProgramCache.setVplTexelReads(mVpls.texelReads());
    mStats.vplWindows = int(mVpls.windows());
    mStats.vplTexelReads = mVpls.texelReads();
    const bool valid = mFrameRendered && !layoutChanged && r.key == mVplKey;
    r.frozen = valid && s.freezeVpls;  // ω_i stays the frozen light's
    r.unchanged =
        valid && in.rsmGeneration != 0 && in.rsmGeneration == mVplRsmGeneration && sameLight(in.light, mVplLight);
    return r;
}

// Split kinds: the glossy VPLs' part of each output apart, filtered at its own radius (outputs.h). (Also
// when this frame shades no glossy VPL: its glossy parts are then 0 and its filter the same.) Returns
// whether the frame splits.
bool ContextImpl::attachGlossyParts(const Settings& s, const FrameInputs& in, bool glossy, FrameOutputs& out) {
    const bool split = splitsKinds(s) && glossy;
    for (const OutputChannel& c : outputChannels()) {
        gl::Texture& part = mGlossyParts[int(c.output)];
        if (!split || !out.has(c.output)) {
            part = gl::Texture();
            continue;
        }
        if (part.width() != in.size.x || part.height() != in.size.y)
            part = gl::Texture(mEnv.label + "/glossy part of " + c.quantity, c.format, in.size.x, in.size.y);
        out.glossyParts[c.output] = part.id();
    }
    return split;
}

// The frame's uniform block: the module's fields, then each unit's own (the filter's, the temporal
// pass's, the technique's), bound at SLC_BINDING_FRAME.
void ContextImpl::uploadUniforms(const Settings& s, const FrameInputs& in, Technique& technique, float patchFrames,
                                 bool split) {
    mUniforms = frameUniforms(s, in, mVpls);
    mUniforms.splitKinds = split ? 1u : 0u;
    Filter::fillUniforms(mUniforms, s);
    TemporalAccumulation::fillUniforms(mUniforms, s, in);
    mUniforms.glossyPatch = s.glossyVpls == GlossyVpls::Patch ? 1u : 0u;
    mUniforms.patchFrames = patchFrames;
    mUniforms.siteImportance = s.siteSampling == SiteSampling::Importance ? 1u : 0u;
    mUniforms.visibilityEpsilon = s.visibility != Visibility::Off ? mBvh.epsilon(s.visibilityEpsilon) : 0.0f;
    mUniforms.visibilityThreshold = s.visibilityRayThreshold * s.delta;
    technique.fillUniforms(mUniforms, s, in);
    mFrameBlock.upload(&mUniforms, sizeof(mUniforms));
    glBindBufferBase(GL_UNIFORM_BUFFER, shared::SLC_BINDING_FRAME, mFrameBlock.id());
}

// Inputs that work but cost every frame what they need not: said once a context.
void ContextImpl::warnOnce(const Settings& s, const FrameInputs& in, bool accumulating) {
    if (accumulating && in.rsmGeneration == 0 && !mWarnedRsmGeneration) {
        mWarnedRsmGeneration = true;
        warn(
            "FrameInputs::rsmGeneration is 0 under temporal accumulation: every frame counts as a change of the "
            "RSM and the change test drops history (give it a number that changes with the light and the "
            "scene)");
    }
    if (s.visibility != Visibility::Off && in.geometry.version == 0 && !mWarnedGeometryVersion) {
        mWarnedGeometryVersion = true;
        warn(
            "FrameInputs::geometry.version is 0: the BVH is rebuilt every frame (give it a number that changes "
            "with the geometry)");
    }
}

void ContextImpl::bindVisibility(const FrameInputs& in) {
    mBvh.bind();
    glBindTextureUnit(GLuint(shared::SLC_UNIT_OCCLUSION_DATA), in.occlusion.data);
    glBindTextureUnit(GLuint(shared::SLC_UNIT_OCCLUSION_TEXTURES), in.occlusion.textures);
    mStats.visibility = mBvh.stats();
    mStats.visibility.epsilon = mUniforms.visibilityEpsilon;
}

// Stage vpl_generation: the VPLs anew, or their ranges over kept raw VPLs, or nothing (frozen, reused).
void ContextImpl::generateVpls(FrameContext& frame, const VplReuse& vpls) {
    // Ranges scaled by the receivers follow the camera: an unchanged RSM then keeps its raw VPLs only.
    if (vpls.frozen || (vpls.unchanged && !vpls.key.receiverScaled)) {
        mStats.skippedPasses.push_back(vpls.frozen ? "vpl_generation (frozen)" : "vpl_generation (reused)");
        return;
    }
    gl::PassTimer::Scope pass(mTimer, "vpl_generation");
    if (vpls.unchanged) mStats.skippedPasses.push_back("vpl_generation.generate (reused)");
    else
        mGenerator.generate(frame);
    mGenerator.assignRanges(frame);
    mVplKey = vpls.key;
    mVplRsmGeneration = frame.inputs.rsmGeneration;
    mVplLight = frame.inputs.light;
}

// Stage cull_shade: the technique's culling and shading into the outputs.
void ContextImpl::shadeStage(Technique& technique, FrameContext& frame, const FrameOutputs& out, bool glossy) {
    const Settings& s = frame.settings;
    if (s.visibility != Visibility::Off && s.counters) timeShadingWithoutVisibility(technique, frame, out);
    if (s.counters) mVpls.clearCounters();
    {
        gl::PassTimer::Scope pass(mTimer, "cull_shade");
        technique.shade(frame, out);
    }
    if (!glossy) {
        mStats.skippedPasses.push_back("glossy_vpl_generation");
        mStats.skippedPasses.push_back("glossy_shading");
    } else if (!includesGlossy(s.kinds)) {
        mStats.skippedPasses.push_back("glossy_shading");
    }
    if (!includesDiffuse(s.kinds)) mStats.skippedPasses.push_back("diffuse_shading");
}

// Stage filter: each filtered output (and its glossy part) through the edge-aware filter, with its
// history's sample counts under accumulation.
void ContextImpl::filterStage(FrameContext& frame, const FrameOutputs& out, bool accumulating) {
    if (!frame.settings.filter) {
        mStats.skippedPasses.push_back("filter");
        return;
    }
    gl::PassTimer::Scope pass(mTimer, "filter");
    using Part = TemporalAccumulation::Part;
    mFilter.prepare(frame);
    for (const OutputChannel& c : outputChannels()) {
        if (!c.filtered || !out.has(c.output)) continue;
        mFilter.run(frame, out[c.output], accumulating ? mTemporal.history(c.output) : 0, out.glossyParts[c.output],
                    accumulating && out.split() ? mTemporal.history(c.output, Part::GlossyPart) : 0);
    }
}

// With visibility and counters: the frame's shading pass once more with visibility off, timed on a timer of
// its own, before the frame's own pass (which then writes every output, list and counter anew), so that
// the stats can tell the shadow rays' share of cull_shade (VisibilityStats::traceMs). Both run the same
// lists and counters; only the rays differ.
void ContextImpl::timeShadingWithoutVisibility(Technique& technique, const FrameContext& frame,
                                               const FrameOutputs& out) {
    Settings withoutVisibility = frame.settings;
    withoutVisibility.visibility = Visibility::Off;
    FrameStats scratch;  // what the pass reports of itself is the frame's own pass's to say
    FrameContext baseline{withoutVisibility, frame.inputs,   frame.uniforms,          frame.vpls,
                          frame.proxy,       frame.programs, mTimerWithoutVisibility, scratch,
                          frame.label};
    mTimerWithoutVisibility.beginFrame();
    try {
        gl::PassTimer::Scope pass(mTimerWithoutVisibility, "cull_shade");
        technique.shade(baseline, out);
    } catch (...) {
        mTimerWithoutVisibility.abandonFrame();
        throw;
    }
    mTimerWithoutVisibility.endFrame();
}

double ContextImpl::passMs(const std::vector<gl::TimedPass>& passes, const char* name) {
    double ms = 0.0;
    for (const gl::TimedPass& p : passes)
        if (p.name == name) ms += p.ms;
    return ms;
}

void ContextImpl::timeTrace(FrameStats& out) {
    mTimerWithoutVisibility.waitForAll();
    out.visibility.cullShadeWithoutVisibilityMs = passMs(mTimerWithoutVisibility.latest(), "cull_shade");
    out.visibility.traceMs = passMs(mTimer.latest(), "cull_shade") - out.visibility.cullShadeWithoutVisibilityMs;
}

// A warning of the frame's (FrameStats::warnings), also as a GL debug message for hosts that log them.
void ContextImpl::warn(const std::string& text) {
    mStats.warnings.push_back(text);
    const std::string message = mEnv.label + ": " + text;
    glDebugMessageInsert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_PERFORMANCE, 0, GL_DEBUG_SEVERITY_MEDIUM,
                         GLsizei(message.size()), message.c_str());
}

}  // namespace slc::detail
