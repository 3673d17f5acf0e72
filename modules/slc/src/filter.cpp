#include "filter.h"

#include <algorithm>

namespace slc::detail {

namespace {
ProgramDesc filterProgram(int axis, bool temporal, FilterEdge edge, bool split) {
    ProgramDesc desc = ProgramDesc::computeStage("slc/slc_filter.comp", axis == 0 ? "filter x" : "filter y")
                           .define("SLC_FILTER_AXIS", axis);
    // The depth-weighted filter keeps the weights it had before the plane weight and accumulation existed
    // (no define at all).
    if (edge == FilterEdge::Plane) desc.define("SLC_FILTER_PLANE", 1).label += " (plane)";
    if (temporal) desc.define("SLC_FILTER_TEMPORAL", 1).label += " (accumulated)";
    if (split) desc.define("SLC_FILTER_SPLIT", 1).label += " (split kinds)";
    return desc;
}
ProgramDesc guideProgram() { return ProgramDesc::computeStage("slc/slc_filter_guide.comp", "filter guide"); }
}  // namespace

std::vector<ProgramDesc> Filter::programs() {
    std::vector<ProgramDesc> out{guideProgram()};
    for (FilterEdge edge : allValues<FilterEdge>())
        for (bool temporal : {false, true})
            for (bool split : {false, true})
                for (int axis = 0; axis < 2; ++axis) out.push_back(filterProgram(axis, temporal, edge, split));
    return out;
}

void Filter::fillUniforms(shared::SlcFrameUniforms& u, const Settings& s) {
    u.filterDepthSigma = shared::SLC_FILTER_DEPTH_SIGMA;
    u.filterRadius = std::max(s.interleave, shared::SLC_FILTER_MIN_RADIUS);
    u.glossyFilterRadius = std::max(s.glossyInterleave, shared::SLC_FILTER_MIN_RADIUS);
}

void Filter::prepare(FrameContext& frame) {
    const glm::ivec2 size = frame.inputs.size;
    if (mGuide.width() != size.x || mGuide.height() != size.y)
        mGuide = gl::Texture(frame.name("filter guide"), GL_RGBA32UI, size.x, size.y);
    glUseProgram(frame.programs.get(guideProgram()).id());
    frame.bindSurface();
    glBindImageTexture(shared::SLC_IMAGE_OUTPUT, mGuide.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32UI);
    frame.dispatchOverPixels();
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void Filter::run(FrameContext& frame, GLuint irradiance, GLuint history, GLuint glossyPart, GLuint glossyHistory) {
    const glm::ivec2 size = frame.inputs.size;
    auto fit = [&](gl::Texture& t, const char* name) {
        if (t.width() != size.x || t.height() != size.y) t = gl::Texture(frame.name(name), GL_RGBA32F, size.x, size.y);
    };
    fit(mTemporary, "filter temporary");
    const bool split = glossyPart != 0;
    if (split) fit(mGlossyTemporary, "filter temporary of the glossy part");
    else
        mGlossyTemporary = gl::Texture();
    const GLuint source[2] = {irradiance, mTemporary.id()}, target[2] = {mTemporary.id(), irradiance};
    for (int axis = 0; axis < 2; ++axis) {
        glUseProgram(frame.programs.get(filterProgram(axis, history != 0, frame.settings.filterEdge, split)).id());
        glBindTextureUnit(shared::SLC_UNIT_FILTER_GUIDE, mGuide.id());
        if (history) glBindTextureUnit(shared::SLC_UNIT_TEMPORAL_HISTORY, history);
        glBindTextureUnit(shared::SLC_UNIT_PASS_INPUT, source[axis]);
        glBindImageTexture(shared::SLC_IMAGE_OUTPUT, target[axis], 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        if (split) {
            // x: the part ─► its temporary; y: its temporary, added into E.
            if (glossyHistory) glBindTextureUnit(shared::SLC_UNIT_GLOSSY_TEMPORAL_HISTORY, glossyHistory);
            glBindTextureUnit(shared::SLC_UNIT_GLOSSY_PART_INPUT, axis == 0 ? glossyPart : mGlossyTemporary.id());
            if (axis == 0)
                glBindImageTexture(shared::SLC_IMAGE_GLOSSY_OUTPUT, mGlossyTemporary.id(), 0, GL_FALSE, 0,
                                   GL_WRITE_ONLY, GL_RGBA32F);
        }
        frame.dispatchOverPixels();
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
}

}  // namespace slc::detail
