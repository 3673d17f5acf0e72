#include "temporal.h"

#include <algorithm>
#include <cmath>

namespace slc::detail {

namespace {

ProgramDesc reprojectProgram(bool writesReceivers, bool keep) {
    return ProgramDesc::computeStage("slc/temporal/slc_temporal_reproject.comp",
                                     keep ? "temporal reproject" : "temporal drop")
        .define("SLC_TEMPORAL_WRITES_SURFACE", writesReceivers)
        .define("SLC_TEMPORAL_KEEP", keep);
}
ProgramDesc gradientProgram() {
    return ProgramDesc::computeStage("slc/temporal/slc_temporal_gradient.comp", "temporal gradient");
}
ProgramDesc blendProgram() {
    return ProgramDesc::computeStage("slc/temporal/slc_temporal_blend.comp", "temporal blend");
}

// The settings whose change alters what a frame estimates (so a history of the old frames would not
// converge to the new image). The method, bound, tile, counters and the filter do not: every method has
// the same image, and the filter reads the history without entering it.
// The filter is here too: with glossy groups it decides whether the glossy VPLs' part is a history of its
// own (split kinds) or inside E's, so a toggle kept a history that missed a part (0.077x the mean E after
// 12 frames of an all-glossy RSM).
bool sameEstimator(const Settings& a, const Settings& b) {
    return a.filter == b.filter && a.seed == b.seed && a.vplSeed == b.vplSeed && a.delta == b.delta &&
           a.vplSites == b.vplSites && a.interleave == b.interleave && a.glossyInterleave == b.glossyInterleave &&
           a.kinds == b.kinds && a.glossyReceivers == b.glossyReceivers && a.receiverRoulette == b.receiverRoulette &&
           a.minDistance == b.minDistance && a.freezeVpls == b.freezeVpls && a.temporalChange == b.temporalChange &&
           a.glossyVpls == b.glossyVpls && a.siteSampling == b.siteSampling && a.visibility == b.visibility &&
           a.visibilityEpsilon == b.visibilityEpsilon && a.visibilityRayThreshold == b.visibilityRayThreshold;
}
glm::mat4 viewProjOf(const FrameInputs& in) { return in.proj * in.view; }
glm::mat4 previousViewProjOf(const FrameInputs& in) {
    return in.previousViewProj == glm::mat4(0.0f) ? viewProjOf(in) : in.previousViewProj;
}

// Reads a texture back with the pack state at its defaults and no pack buffer, giving the host's back.
std::vector<float> downloadRgba32f(const gl::Texture& texture) {
    GLint packBuffer = 0, alignment = 4, rowLength = 0, skipRows = 0, skipPixels = 0, imageHeight = 0, skipImages = 0;
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &packBuffer);
    const std::pair<GLenum, GLint*> pack[] = {{GL_PACK_ALIGNMENT, &alignment},      {GL_PACK_ROW_LENGTH, &rowLength},
                                              {GL_PACK_SKIP_ROWS, &skipRows},       {GL_PACK_SKIP_PIXELS, &skipPixels},
                                              {GL_PACK_IMAGE_HEIGHT, &imageHeight}, {GL_PACK_SKIP_IMAGES, &skipImages}};
    for (const auto& [name, value] : pack) glGetIntegerv(name, value);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    for (const auto& [name, value] : pack) glPixelStorei(name, name == GL_PACK_ALIGNMENT ? 4 : 0);
    std::vector<float> out(std::size_t(texture.width()) * std::size_t(texture.height()) * 4);
    glGetTextureImage(texture.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    for (const auto& [name, value] : pack) glPixelStorei(name, *value);
    glBindBuffer(GL_PIXEL_PACK_BUFFER, GLuint(packBuffer));
    return out;
}

}  // namespace

std::vector<ProgramDesc> TemporalAccumulation::programs() {
    std::vector<ProgramDesc> out;
    for (bool writesReceivers : {false, true})
        for (bool keep : {false, true}) out.push_back(reprojectProgram(writesReceivers, keep));
    out.push_back(gradientProgram());
    out.push_back(blendProgram());
    return out;
}

TemporalAccumulation::Plan TemporalAccumulation::plan(const Settings& s, const FrameInputs& in) {
    Plan p;
    if (!mHasHistory) p.reset = "first frame";
    else if (in.frameIndex != mFrameIndex + 1u)
        p.reset = "frame index";
    else if (in.size != mSize)
        p.reset = "size";
    else if (!sameEstimator(s, mEstimator) || in.sceneVplKinds != mSceneKinds)
        p.reset = "settings";
    // With visibility, other occluders make another image: a new geometry version drops the history; an
    // unknown one (0) is handled as a changed light (the gradient test, or a reset).
    const bool visibility = s.visibility != Visibility::Off;
    const std::uint64_t geometry = visibility ? in.geometry.version : 0;
    if (*p.reset == '\0' && visibility && geometry != 0 && geometry != mGeometryVersion) p.reset = "geometry";
    const bool lightChanged = in.rsmGeneration == 0 || in.rsmGeneration != mRsmGeneration ||
                              !sameLight(in.light, mLight) || (visibility && geometry == 0);
    if (*p.reset == '\0' && lightChanged && s.temporalChange == TemporalChange::Reset) p.reset = "light";
    p.keep = *p.reset == '\0';
    p.gradient = p.keep && lightChanged;
    p.keepViewDependent = p.keep && previousViewProjOf(in) == viewProjOf(in) && viewProjOf(in) == mViewProj;
    mFrames = p.keep ? std::min(mFrames + 1.0f, float(s.historyCap)) : 1.0f;
    mHasHistory = true;
    mFrameIndex = in.frameIndex;
    mEstimator = s;
    mSceneKinds = in.sceneVplKinds;
    mRsmGeneration = in.rsmGeneration;
    mGeometryVersion = geometry;
    mLight = in.light;
    mViewProj = viewProjOf(in);
    return p;
}

void TemporalAccumulation::fillUniforms(shared::SlcFrameUniforms& u, const Settings& s, const FrameInputs& in) {
    u.viewProj = viewProjOf(in);
    u.previousViewProj = previousViewProjOf(in);
    u.temporalStill = u.previousViewProj == u.viewProj ? 1u : 0u;
    u.historyCap = float(s.historyCap);
    u.temporalBlock = std::max(s.interleave, shared::SLC_TEMPORAL_MIN_BLOCK);
    u.temporalFilterFull = std::max(1.0f, float(s.interleave * s.interleave) * shared::SLC_TEMPORAL_FILTER_FULL_SHARE);
    u.glossyTemporalFilterFull =
        std::max(1.0f, float(s.interleave * s.glossyInterleave) * shared::SLC_TEMPORAL_FILTER_FULL_SHARE);
}

void TemporalAccumulation::ensure(glm::ivec2 size, const FrameOutputs& out, const std::string& label) {
    auto make = [&](gl::Texture& t, GLenum format, const std::string& name) {
        if (t.width() != size.x || t.height() != size.y) t = gl::Texture(label + "/" + name, format, size.x, size.y);
    };
    for (int i = 0; i < 2; ++i) make(mReceivers[i], GL_RGBA32UI, "temporal receivers " + std::to_string(i));
    for (const OutputChannel& c : outputChannels())
        for (int part = 0; part < int(Part::Count); ++part) {
            Channel& channel = mChannels[int(c.output)][part];
            if (!out.has(c.output) || (part == int(Part::GlossyPart) && !out.split())) {
                channel = Channel{};
                continue;
            }
            const std::string name = std::string(c.quantity) + (part == int(Part::GlossyPart) ? " glossy part" : "");
            for (int i = 0; i < 2; ++i)
                make(channel.history[i], GL_RGBA32F, "temporal history " + name + " " + std::to_string(i));
            make(channel.reprojected, GL_RGBA32F, "temporal reprojected " + name);
        }
    mSize = size;
}

void TemporalAccumulation::accumulate(FrameContext& frame, const FrameOutputs& out, const Plan& plan) {
    const bool fresh = mReceivers[0].width() != frame.inputs.size.x || mReceivers[0].height() != frame.inputs.size.y;
    ensure(frame.inputs.size, out, frame.label);
    mCurrent = 1 - mCurrent;
    const int last = 1 - mCurrent;
    bool receiversWritten = false;
    for (const OutputChannel& c : outputChannels()) {
        for (int part = 0; part < int(Part::Count); ++part) {
            if (!out.has(c.output) || (part == int(Part::GlossyPart) && !out.split())) continue;
            Channel& channel = mChannels[int(c.output)][part];
            const GLuint image = part == int(Part::GlossyPart) ? out.glossyParts[c.output] : out[c.output];
            // A history texture made this frame holds nothing yet: nothing is kept from it.
            const bool keep = !fresh && (c.viewDependent ? plan.keepViewDependent : plan.keep);
            glUseProgram(frame.programs.get(reprojectProgram(!receiversWritten, keep)).id());
            frame.bindSurface();
            glBindTextureUnit(shared::SLC_UNIT_TEMPORAL_HISTORY, channel.history[last].id());
            glBindTextureUnit(shared::SLC_UNIT_TEMPORAL_SURFACE, mReceivers[last].id());
            glBindImageTexture(shared::SLC_IMAGE_TEMPORAL_REPROJECTED, channel.reprojected.id(), 0, GL_FALSE, 0,
                               GL_WRITE_ONLY, GL_RGBA32F);
            glBindImageTexture(shared::SLC_IMAGE_TEMPORAL_SURFACE, mReceivers[mCurrent].id(), 0, GL_FALSE, 0,
                               GL_WRITE_ONLY, GL_RGBA32UI);
            frame.dispatchOverPixels();
            glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
            receiversWritten = true;

            glBindImageTexture(shared::SLC_IMAGE_TEMPORAL_FRAME, image, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
            glBindImageTexture(shared::SLC_IMAGE_TEMPORAL_REPROJECTED, channel.reprojected.id(), 0, GL_FALSE, 0,
                               GL_READ_WRITE, GL_RGBA32F);
            if (keep && plan.gradient) {
                glUseProgram(frame.programs.get(gradientProgram()).id());
                const int side = frame.uniforms.temporalBlock, group = shared::SLC_PIXEL_GROUP;
                const std::size_t blocksX = groupsFor(std::size_t(frame.inputs.size.x), side);
                const std::size_t blocksY = groupsFor(std::size_t(frame.inputs.size.y), side);
                glDispatchCompute(groupsFor(blocksX, group), groupsFor(blocksY, group), 1);
                glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
            }
            glUseProgram(frame.programs.get(blendProgram()).id());
            glBindImageTexture(shared::SLC_IMAGE_TEMPORAL_HISTORY, channel.history[mCurrent].id(), 0, GL_FALSE, 0,
                               GL_WRITE_ONLY, GL_RGBA32F);
            frame.dispatchOverPixels();
            glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
        }
    }
}

GLuint TemporalAccumulation::history(Output output, Part part) const {
    return mChannels[int(output)][int(part)].history[mCurrent].id();
}

void TemporalAccumulation::release() {
    for (auto& output : mChannels)
        for (Channel& c : output) c = Channel{};
    for (gl::Texture& t : mReceivers) t = gl::Texture{};
    mHasHistory = false;
    mSize = {0, 0};
}

std::size_t TemporalAccumulation::bytes() const {
    std::size_t total = 0;
    auto add = [&](const gl::Texture& t) { total += std::size_t(t.width()) * std::size_t(t.height()) * kTexelBytes; };
    for (const auto& output : mChannels)
        for (const Channel& c : output) {
            add(c.history[0]);
            add(c.history[1]);
            add(c.reprojected);
        }
    add(mReceivers[0]);
    add(mReceivers[1]);
    return total;
}

std::vector<glm::vec4> TemporalAccumulation::download(Output output) const {
    const gl::Texture& history = mChannels[int(output)][int(Part::Output)].history[mCurrent];
    if (!history.id()) return {};
    const std::vector<float> values = downloadRgba32f(history);
    std::vector<glm::vec4> out(values.size() / 4);
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = {values[4 * i], values[4 * i + 1], values[4 * i + 2], values[4 * i + 3]};
    return out;
}

TemporalStats TemporalAccumulation::stats(const Plan& plan) const {
    TemporalStats out;
    out.accumulating = true;
    out.kept = plan.keep;
    out.reset = plan.reset;
    out.gradient = plan.gradient;
    out.historyBytes = bytes();
    const Channel& e = mChannels[int(Output::Irradiance)][int(Part::Output)];
    if (!e.reprojected.id()) return out;
    const std::vector<float> history = downloadRgba32f(e.history[mCurrent]);
    const std::vector<float> reprojected = downloadRgba32f(e.reprojected);
    double surfaces = 0.0, frames = 0.0, rejected = 0.0;
    for (std::size_t i = 3; i < history.size(); i += 4) {
        if (reprojected[i] < 0.0f) continue;  // no surface
        surfaces += 1.0;
        frames += history[i];
        if (plan.keep && reprojected[i] == 0.0f) rejected += 1.0;
    }
    if (surfaces > 0.0) {
        out.meanHistory = frames / surfaces;
        out.rejectedShare = rejected / surfaces;
    }
    return out;
}

}  // namespace slc::detail

namespace slc {

// Frame f draws with each seed advanced by f steps of a Weyl sequence (odd steps, so 2^32 frames pass before
// a seed repeats: the two halves of 2^64/φ), so frame 0 is the set of Settings::seed and vplSeed.
Settings accumulationFrameSettings(const Settings& settings, std::uint32_t frameIndex) {
    constexpr std::uint32_t kSeedStep = 0x9E3779B9u, kVplSeedStep = 0x7F4A7C15u;
    Settings s = settings;
    s.seed = settings.seed + frameIndex * kSeedStep;
    s.vplSeed = settings.vplSeed + frameIndex * kVplSeedStep;
    return s;
}

}  // namespace slc
