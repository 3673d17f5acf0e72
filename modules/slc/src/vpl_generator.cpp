#include "vpl_generator.h"

#include "vpl_buffers.h"

namespace slc::detail {

namespace {
ProgramDesc generateProgram() { return ProgramDesc::computeStage("slc/slc_vpl_generate.comp", "generate VPLs"); }
ProgramDesc rangeProgram() { return ProgramDesc::computeStage("slc/slc_vpl_range.comp", "range pass"); }
GLuint groupsFor(int count, int group) { return GLuint((count + group - 1) / group); }
}  // namespace

std::vector<ProgramDesc> VplGenerator::programs() { return {generateProgram(), rangeProgram()}; }

void VplGenerator::run(FrameContext& frame) {
    // Live counts are rebuilt every frame by the range pass.
    frame.vpls.resetClassRanges();
    frame.vpls.bind();
    // Unused entries (0, possible with the host's RSM decode) are skipped, as bindSurface does.
    for (GLuint i = 0; i < 4; ++i)
        if (frame.inputs.rsm[i]) glBindTextureUnit(GLuint(shared::SLC_UNIT_RSM0) + i, frame.inputs.rsm[i]);
    {
        gl::DebugGroup group("slc: generate VPLs");
        glUseProgram(frame.programs.get(generateProgram()).id());
        glDispatchCompute(groupsFor(frame.vpls.sites(), shared::SLC_GENERATE_GROUP), 1, 1);
    }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    {
        gl::DebugGroup group("slc: range pass");
        glUseProgram(frame.programs.get(rangeProgram()).id());
        // Work groups (class, kind); glossy rows only when the scene can produce glossy VPLs.
        glDispatchCompute(frame.uniforms.classCount, frame.vpls.glossyGenerated() ? 2 : 1, 1);
    }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT);
}

}  // namespace slc::detail
