#include "state_guard.h"

#include <slc/shared.h>

#include <algorithm>

namespace slc::detail {

namespace {
constexpr GLuint kUnits = GLuint(shared::SLC_UNITS);
constexpr GLuint kImages = GLuint(shared::SLC_IMAGES);
constexpr GLuint kStorage = GLuint(shared::SLC_STORAGE_BINDINGS);

GLboolean enabled(GLenum cap) { return glIsEnabled(cap); }
void set(GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); }

// Enables a host may leave on that change what a raster pass draws (a restart index that cuts the proxy
// mesh, a logic op on the sums, coverage that drops fragments, an offset, clip planes): off in every pass.
constexpr GLenum kRasterPassDisables[] = {GL_PRIMITIVE_RESTART,    GL_PRIMITIVE_RESTART_FIXED_INDEX,
                                          GL_COLOR_LOGIC_OP,       GL_SAMPLE_ALPHA_TO_COVERAGE,
                                          GL_SAMPLE_ALPHA_TO_ONE,  GL_SAMPLE_COVERAGE,
                                          GL_SAMPLE_MASK,          GL_SAMPLE_SHADING,
                                          GL_POLYGON_OFFSET_FILL,  GL_POLYGON_OFFSET_LINE,
                                          GL_POLYGON_OFFSET_POINT, GL_FRAMEBUFFER_SRGB,
                                          GL_PROGRAM_POINT_SIZE,   GL_DITHER,
                                          GL_LINE_SMOOTH,          GL_POLYGON_SMOOTH,
                                          GL_MULTISAMPLE,          GL_CLIP_DISTANCE0,
                                          GL_CLIP_DISTANCE0 + 1,   GL_CLIP_DISTANCE0 + 2,
                                          GL_CLIP_DISTANCE0 + 3,   GL_CLIP_DISTANCE0 + 4,
                                          GL_CLIP_DISTANCE0 + 5,   GL_CLIP_DISTANCE0 + 6,
                                          GL_CLIP_DISTANCE0 + 7};  // GL 4.5 has at least 8 clip distances
}  // namespace

void setRasterPassState() {
    for (GLenum cap : kRasterPassDisables) glDisable(cap);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glDepthRange(0.0, 1.0);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
}

StateGuard::StateGuard(GLenum conservativeEnable) : mConservative(conservativeEnable) {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &mDrawFramebuffer);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &mReadFramebuffer);
    for (GLenum cap : kRasterPassDisables) mRasterEnables.push_back(enabled(cap));
    glGetIntegerv(GL_CLIP_ORIGIN, &mClipOrigin);
    glGetIntegerv(GL_CLIP_DEPTH_MODE, &mClipDepthMode);
    glGetIntegerv(GL_PROVOKING_VERTEX, &mProvokingVertex);
    glGetDoublev(GL_DEPTH_RANGE, mDepthRange);
    glGetIntegerv(GL_VIEWPORT, mViewport);
    glGetIntegerv(GL_SCISSOR_BOX, mScissor);
    glGetIntegerv(GL_CURRENT_PROGRAM, &mProgram);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &mVertexArray);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &mArrayBuffer);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &mActiveTexture);
    glGetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &mStorageBuffer);
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &mUniformBuffer);
    mStencilTest = enabled(GL_STENCIL_TEST);
    mRasterizerDiscard = enabled(GL_RASTERIZER_DISCARD);
    glGetIntegerv(GL_POLYGON_MODE, mPolygonMode);
    mDepthTest = enabled(GL_DEPTH_TEST);
    mBlend = enabled(GL_BLEND);
    mCullFace = enabled(GL_CULL_FACE);
    mScissorTest = enabled(GL_SCISSOR_TEST);
    mDepthClamp = enabled(GL_DEPTH_CLAMP);
    if (mConservative) mConservativeEnabled = enabled(mConservative);
    glGetBooleanv(GL_COLOR_WRITEMASK, mColorMask);
    glGetIntegerv(GL_CULL_FACE_MODE, &mCullFaceMode);
    glGetIntegerv(GL_FRONT_FACE, &mFrontFace);
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &mBlendEquation[0]);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &mBlendEquation[1]);
    glGetIntegerv(GL_BLEND_SRC_RGB, &mBlendFunc[0]);
    glGetIntegerv(GL_BLEND_DST_RGB, &mBlendFunc[1]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &mBlendFunc[2]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &mBlendFunc[3]);
    mTextures2d.resize(kUnits);
    mTexturesArray.resize(kUnits);
    mTexturesBuffer.resize(kUnits);
    mSamplers.resize(kUnits);
    for (GLuint unit = 0; unit < kUnits; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &mTextures2d[unit]);
        glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &mTexturesArray[unit]);
        glGetIntegerv(GL_TEXTURE_BINDING_BUFFER, &mTexturesBuffer[unit]);
        glGetIntegerv(GL_SAMPLER_BINDING, &mSamplers[unit]);
        glBindSampler(unit, 0);  // the module's textures sample with their own (single-level) parameters
    }
    for (GLuint image = 0; image < kImages; ++image) {
        ImageUnit& u = mImages[image];
        glGetIntegeri_v(GL_IMAGE_BINDING_NAME, image, &u.name);
        glGetIntegeri_v(GL_IMAGE_BINDING_LEVEL, image, &u.level);
        glGetIntegeri_v(GL_IMAGE_BINDING_LAYERED, image, &u.layered);
        glGetIntegeri_v(GL_IMAGE_BINDING_LAYER, image, &u.layer);
        glGetIntegeri_v(GL_IMAGE_BINDING_ACCESS, image, &u.access);
        glGetIntegeri_v(GL_IMAGE_BINDING_FORMAT, image, &u.format);
    }
    auto indexed = [](GLenum binding, GLenum start, GLenum size, GLuint index) {
        IndexedBuffer b;
        GLint name = 0;
        glGetIntegeri_v(binding, index, &name);
        b.name = GLuint(name);
        glGetInteger64i_v(start, index, &b.offset);
        glGetInteger64i_v(size, index, &b.size);
        return b;
    };
    // Bindings past the driver's last do not exist (the module uses its window bindings only where they do).
    GLint driverBindings = 0;
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &driverBindings);
    for (GLuint i = 0; i < std::min(kStorage, GLuint(std::max(driverBindings, 0))); ++i)
        mStorage.push_back(indexed(GL_SHADER_STORAGE_BUFFER_BINDING, GL_SHADER_STORAGE_BUFFER_START,
                                   GL_SHADER_STORAGE_BUFFER_SIZE, i));
    mUniform = indexed(GL_UNIFORM_BUFFER_BINDING, GL_UNIFORM_BUFFER_START, GL_UNIFORM_BUFFER_SIZE,
                       GLuint(shared::SLC_BINDING_FRAME));
}

StateGuard::~StateGuard() {
    for (std::size_t i = 0; i < mRasterEnables.size(); ++i) set(kRasterPassDisables[i], mRasterEnables[i]);
    glClipControl(GLenum(mClipOrigin), GLenum(mClipDepthMode));
    glDepthRange(mDepthRange[0], mDepthRange[1]);
    glProvokingVertex(GLenum(mProvokingVertex));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(mDrawFramebuffer));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(mReadFramebuffer));
    glViewport(mViewport[0], mViewport[1], mViewport[2], mViewport[3]);
    glScissor(mScissor[0], mScissor[1], mScissor[2], mScissor[3]);
    // A program the host deleted while it was current lived only as long as it stayed current: once the
    // module's passes replaced it, it is gone, and 0 is what the host has left.
    glUseProgram(mProgram != 0 && glIsProgram(GLuint(mProgram)) ? GLuint(mProgram) : 0u);
    glBindVertexArray(GLuint(mVertexArray));
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(mArrayBuffer));
    set(GL_DEPTH_TEST, mDepthTest);
    set(GL_BLEND, mBlend);
    set(GL_CULL_FACE, mCullFace);
    set(GL_SCISSOR_TEST, mScissorTest);
    set(GL_STENCIL_TEST, mStencilTest);
    set(GL_RASTERIZER_DISCARD, mRasterizerDiscard);
    glPolygonMode(GL_FRONT_AND_BACK, GLenum(mPolygonMode[0]));
    set(GL_DEPTH_CLAMP, mDepthClamp);
    if (mConservative) set(mConservative, mConservativeEnabled);
    glColorMask(mColorMask[0], mColorMask[1], mColorMask[2], mColorMask[3]);
    glCullFace(GLenum(mCullFaceMode));
    glFrontFace(GLenum(mFrontFace));
    glBlendEquationSeparate(GLenum(mBlendEquation[0]), GLenum(mBlendEquation[1]));
    glBlendFuncSeparate(GLenum(mBlendFunc[0]), GLenum(mBlendFunc[1]), GLenum(mBlendFunc[2]), GLenum(mBlendFunc[3]));
    for (GLuint unit = 0; unit < kUnits; ++unit) {
        glActiveTexture(GL_TEXTURE0 + unit);
        glBindTexture(GL_TEXTURE_2D, GLuint(mTextures2d[unit]));
        glBindTexture(GL_TEXTURE_2D_ARRAY, GLuint(mTexturesArray[unit]));
        glBindTexture(GL_TEXTURE_BUFFER, GLuint(mTexturesBuffer[unit]));
        glBindSampler(unit, GLuint(mSamplers[unit]));
    }
    glActiveTexture(GLenum(mActiveTexture));
    for (GLuint image = 0; image < kImages; ++image) {
        const ImageUnit& u = mImages[image];
        glBindImageTexture(image, GLuint(u.name), u.level, GLboolean(u.layered), u.layer, GLenum(u.access),
                           GLenum(u.format ? u.format : GL_R8));
    }
    auto restore = [](GLenum target, GLuint index, const IndexedBuffer& b) {
        // A range of size 0 was bound whole (glBindBufferBase), or nothing was bound.
        if (b.name != 0 && b.size > 0) glBindBufferRange(target, index, b.name, GLintptr(b.offset), GLsizeiptr(b.size));
        else
            glBindBufferBase(target, index, b.name);
    };
    for (GLuint i = 0; i < GLuint(mStorage.size()); ++i) restore(GL_SHADER_STORAGE_BUFFER, i, mStorage[i]);
    restore(GL_UNIFORM_BUFFER, GLuint(shared::SLC_BINDING_FRAME), mUniform);
    // glBindBuffer{Base,Range} also set the generic bindings: those last.
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, GLuint(mStorageBuffer));
    glBindBuffer(GL_UNIFORM_BUFFER, GLuint(mUniformBuffer));
}

}  // namespace slc::detail
