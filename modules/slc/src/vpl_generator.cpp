#include "vpl_generator.h"

#include "vpl_buffers.h"

#include <algorithm>

namespace slc::detail {

namespace {
ProgramDesc generateProgram() { return ProgramDesc::computeStage("slc/slc_vpl_generate.comp", "generate VPLs"); }
ProgramDesc receiverScaleProgram() {
    return ProgramDesc::computeStage("slc/slc_receiver_scale.comp", "range pass: receiver scales");
}
ProgramDesc siteCdfProgram(int pass) {
    return ProgramDesc::computeStage("slc/slc_site_cdf.comp", pass == 0 ? "site CDF: rows" : "site CDF: marginal")
        .define("SLC_SITE_CDF_PASS", pass);
}
ProgramDesc offsetsProgram() { return ProgramDesc::computeStage("slc/slc_vpl_offsets.comp", "range pass: offsets"); }
ProgramDesc rangeProgram(std::uint32_t kind) {
    return ProgramDesc::computeStage("slc/slc_vpl_range.comp", kind == shared::SLC_KIND_GLOSSY
                                                                   ? "range pass: glossy ranges"
                                                                   : "range pass: diffuse ranges")
        .define("SLC_RANGE_GLOSSY", kind == shared::SLC_KIND_GLOSSY);
}
}  // namespace

std::vector<ProgramDesc> VplGenerator::programs() {
    return {generateProgram(),
            siteCdfProgram(0),
            siteCdfProgram(1),
            receiverScaleProgram(),
            offsetsProgram(),
            rangeProgram(shared::SLC_KIND_DIFFUSE),
            rangeProgram(shared::SLC_KIND_GLOSSY)};
}

void VplGenerator::generate(FrameContext& frame) {
    // The range pass rebuilds the live counts from the live masks set here.
    frame.vpls.clearLiveMasks();
    frame.vpls.bind();
    // Unused entries (0, possible with the host's RSM decode) are skipped, as bindSurface does.
    for (GLuint i = 0; i < 4; ++i)
        if (frame.inputs.rsm[i]) glBindTextureUnit(GLuint(shared::SLC_UNIT_RSM0) + i, frame.inputs.rsm[i]);
    if (frame.settings.siteSampling == SiteSampling::Importance) {
        gl::PassTimer::Scope pass(frame.timer, "vpl_generation.site_cdf");
        const glm::ivec2 rsm = frame.inputs.rsmSize;
        const int width = std::max(rsm.x, rsm.y) + 1, height = rsm.y + 1;
        if (mSiteCdf.width() != width || mSiteCdf.height() != height)
            mSiteCdf = gl::Texture(frame.name("site CDF"), GL_RGBA32F, width, height);
        glBindImageTexture(shared::SLC_IMAGE_OUTPUT, mSiteCdf.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
        glUseProgram(frame.programs.get(siteCdfProgram(0)).id());
        glDispatchCompute(groupsFor(std::size_t(rsm.y), shared::SLC_RANGE_GROUP), 1, 1);
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        glUseProgram(frame.programs.get(siteCdfProgram(1)).id());
        glDispatchCompute(1, 1, 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
        glBindTextureUnit(shared::SLC_UNIT_SITE_CDF, mSiteCdf.id());
    } else {
        mSiteCdf = gl::Texture();
    }
    gl::PassTimer::Scope pass(frame.timer, "vpl_generation.generate");
    frame.vpls.refreshSlotSites();
    glUseProgram(frame.programs.get(generateProgram()).id());
    const glm::uvec2 groups = spreadGroups(std::size_t(frame.vpls.sites()), shared::SLC_GENERATE_GROUP);
    glDispatchCompute(groups.x, groups.y, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

void VplGenerator::assignRanges(FrameContext& frame) {
    frame.vpls.resetClassRanges();
    frame.vpls.bind();
    if (scalesRangesByReceivers(frame.settings)) {
        gl::PassTimer::Scope pass(frame.timer, "vpl_generation.receiver_scale");
        frame.bindSurface();
        glUseProgram(frame.programs.get(receiverScaleProgram()).id());
        frame.dispatchOverPixels();
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    gl::PassTimer::Scope pass(frame.timer, "vpl_generation.range");
    // (class, kind), then (slot, class, kind); glossy only when the scene can produce glossy VPLs. The
    // generator set the live masks.
    const GLuint classes = frame.uniforms.classCount, kinds = frame.vpls.glossyGenerated() ? 2 : 1;
    const int group = shared::SLC_RANGE_GROUP;
    glUseProgram(frame.programs.get(offsetsProgram()).id());
    glDispatchCompute(groupsFor(classes, group), kinds, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    const glm::uvec2 slotGroups = spreadGroups(frame.vpls.maxClassSlots(), group);
    for (std::uint32_t kind = 0; kind < kinds; ++kind) {
        glUseProgram(frame.programs.get(rangeProgram(kind)).id());
        glDispatchCompute(slotGroups.x, classes, slotGroups.y);
    }
    // The readers fetch the compacted records as buffer texels (VplBuffers::texelReads) or storage words.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT);
}

}  // namespace slc::detail
