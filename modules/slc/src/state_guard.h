// The host's GL state, given back: Context::render backs up every piece of state the module's passes
// touch and restores it when the frame ends (as Dear ImGui's OpenGL 3 back end does around its draws), so a
// host that sets its viewport on resize and enables depth test once keeps rendering correctly.
//
// Backed up and restored: draw and read framebuffers, viewport, scissor box; the program, vertex array and
// array buffer; depth test, blend, face culling, scissor test, stencil test, rasterizer discard, depth
// clamp, the conservative-raster enable (where the driver has one); cull face, front face, polygon mode,
// blend equations and functions, colour mask; the generic shader-storage and uniform buffer bindings;
// the active texture unit and, on units 0 .. SLC_UNITS − 1, the 2D, 2D-array and buffer texture bindings and
// the sampler objects; image units 0 .. SLC_IMAGES − 1 (the outputs' and temporal accumulation's);
// shader-storage bindings 0 .. SLC_STORAGE_BINDINGS − 1 (those the driver has)
// and uniform-buffer binding SLC_BINDING_FRAME (name, offset and size each).
//
// Also the fixed-function state of rasterization that the raster methods' passes set to their own
// values in ProxyMesh::begin (setRasterPassState below), so that no host state changes what they compute:
// the enables of kRasterPassDisables (primitive restart, logic op, sample coverage and mask, polygon offset,
// sRGB writes, program point size, dithering, smoothing, multisampling, clip distances 0–7), the clip
// control, the depth range and the provoking vertex.
//
// While the guard lives the module also binds sampler 0 on every unit it reads, so a host sampler with a
// mipmap filter cannot make the module's single-level textures incomplete.
#pragma once

#include <glkit/gl.h>
#include <slc/shared.h>

#include <vector>

namespace slc::detail {

// The fixed-function state a raster pass depends on, set to the module's values (the enables of
// kRasterPassDisables off, clip control GL_LOWER_LEFT / GL_NEGATIVE_ONE_TO_ONE, depth range [0, 1], the
// last vertex provoking): ProxyMesh::begin calls it, the guard gives the host's back.
void setRasterPassState();

class StateGuard {
public:
    explicit StateGuard(GLenum conservativeEnable);
    ~StateGuard();
    StateGuard(const StateGuard&) = delete;
    StateGuard& operator=(const StateGuard&) = delete;

private:
    struct IndexedBuffer {
        GLuint name = 0;
        GLint64 offset = 0, size = 0;
    };
    struct ImageUnit {
        GLint name = 0, level = 0, layered = 0, layer = 0, access = 0, format = 0;
    };
    GLenum mConservative;
    GLint mDrawFramebuffer = 0, mReadFramebuffer = 0, mViewport[4] = {}, mScissor[4] = {};
    GLint mProgram = 0, mVertexArray = 0, mArrayBuffer = 0, mActiveTexture = 0, mStorageBuffer = 0, mUniformBuffer = 0;
    GLboolean mDepthTest = GL_FALSE, mBlend = GL_FALSE, mCullFace = GL_FALSE, mScissorTest = GL_FALSE,
              mStencilTest = GL_FALSE, mRasterizerDiscard = GL_FALSE, mDepthClamp = GL_FALSE,
              mConservativeEnabled = GL_FALSE, mColorMask[4] = {};
    GLint mCullFaceMode = 0, mFrontFace = 0, mPolygonMode[2] = {}, mBlendEquation[2] = {}, mBlendFunc[4] = {};
    std::vector<GLint> mTextures2d, mTexturesArray, mTexturesBuffer, mSamplers;
    ImageUnit mImages[shared::SLC_IMAGES];
    std::vector<IndexedBuffer> mStorage;
    IndexedBuffer mUniform;
    std::vector<GLboolean> mRasterEnables;  // kRasterPassDisables' enables, in its order
    GLint mClipOrigin = 0, mClipDepthMode = 0, mProvokingVertex = 0;
    GLdouble mDepthRange[2] = {0.0, 1.0};
};

}  // namespace slc::detail
