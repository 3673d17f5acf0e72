#include "filter.h"

#include <algorithm>

namespace slc::detail {

namespace {
ProgramDesc filterProgram(int axis, bool temporal, FilterEdge edge, bool glossyPart) {
    ProgramDesc desc = ProgramDesc::computeStage("slc/slc_filter.comp", axis == 0 ? "filter x" : "filter y").define("SLC_FILTER_AXIS", axis);
    // The depth-weighted filter's program stays what it was before the plane weight and accumulation
    // existed (no define at all).
    if (edge == FilterEdge::Plane) desc.define("SLC_FILTER_PLANE", 1).label += " (plane)";
    if (temporal) desc.define("SLC_FILTER_TEMPORAL", 1).label += " (accumulated)";
    if (glossyPart) desc.define("SLC_FILTER_GLOSSY_PART", 1).label += " (glossy part)";
    return desc;
}
}  // namespace

std::vector<ProgramDesc> Filter::programs() {
    std::vector<ProgramDesc> out;
    for (FilterEdge edge : allValues<FilterEdge>())
        for (bool temporal : {false, true})
            for (bool glossyPart : {false, true})
                for (int axis = 0; axis < 2; ++axis) out.push_back(filterProgram(axis, temporal, edge, glossyPart));
    return out;
}

void Filter::fillUniforms(shared::SlcFrameUniforms& u, const Settings& s) {
    u.filterDepthSigma = shared::SLC_FILTER_DEPTH_SIGMA;
    u.filterNormalPower = shared::SLC_FILTER_NORMAL_POWER;
    u.filterRadius = std::max(s.interleave, shared::SLC_FILTER_MIN_RADIUS);
    u.glossyFilterRadius = std::max(s.glossyInterleave, shared::SLC_FILTER_MIN_RADIUS);
}

void Filter::run(FrameContext& frame, GLuint irradiance, GLuint history) { passes(frame, irradiance, irradiance, history, false); }

void Filter::addGlossyPart(FrameContext& frame, GLuint part, GLuint irradiance, GLuint history) {
    passes(frame, part, irradiance, history, true);
}

void Filter::passes(FrameContext& frame, GLuint from, GLuint to, GLuint history, bool glossyPart) {
    const glm::ivec2 size = frame.inputs.size;
    if (mTemporary.width() != size.x || mTemporary.height() != size.y)
        mTemporary = gl::Texture(frame.name("filter temporary"), GL_RGBA32F, size.x, size.y);
    const GLuint source[2] = {from, mTemporary.id()}, target[2] = {mTemporary.id(), to};
    for (int axis = 0; axis < 2; ++axis) {
        glUseProgram(frame.programs.get(filterProgram(axis, history != 0, frame.settings.filterEdge, glossyPart)).id());
        frame.bindSurface();
        if (history) glBindTextureUnit(shared::SLC_UNIT_TEMPORAL_HISTORY, history);
        glBindTextureUnit(shared::SLC_UNIT_PASS_INPUT, source[axis]);
        // The glossy part's y pass reads what E holds to add to it.
        const GLenum access = glossyPart && axis == 1 ? GL_READ_WRITE : GL_WRITE_ONLY;
        glBindImageTexture(shared::SLC_IMAGE_OUTPUT, target[axis], 0, GL_FALSE, 0, access, GL_RGBA32F);
        frame.dispatchOverPixels();
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
}

}  // namespace slc::detail
