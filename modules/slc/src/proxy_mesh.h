// The raster methods' proxy: one mesh that encloses the unit sphere, drawn instanced (one instance per VPL)
// and mapped onto each VPL's bound in slc_proxy.vert (slcProxyVertex of the shared header).
//
//   proxy vertices vec4[42+4]  an icosahedron subdivided once, on the unit sphere, scaled by 1/inradius
//                              (w = 0), then the 4 NDC corners of the screen quad (w = 1)
//   proxy indices  uint[240+6] 80 faces, counter-clockwise seen from outside, then the quad's 2 triangles
//
// `splat` draws both (each VPL keeps its proxy or its quad, see SLC_PROXY_MAX_NDC); `clustered` draws
// the proxy alone.
//
// The buffers are made once per context. Container objects (vertex arrays, framebuffers) are not shared
// between GL contexts, so a host that renders from a second context sharing the first's objects would find
// names the first context made meaningless there (GL_INVALID_OPERATION, nothing drawn): each proxy pass
// (ProxyMesh::Pass) makes its vertex array and framebuffer in the context current then, and deletes them
// at its end. The pass restores nothing else (see slc.h).
#pragma once

#include <glkit/gl.h>
#include <slc/slc.h>

#include <string>

namespace slc::detail {

class ProxyMesh {
public:
    explicit ProxyMesh(const std::string& label);
    // The proxy's circumradius: its vertices lie at 1/inradius from the centre.
    float circumradius() const { return 1.0f / mInradius; }

    // A run of proxy draws into a framebuffer of its own (`framebuffer()`: no attachments; the caller
    // attaches its targets or sets its default size), at `size`, with the state they share: no depth test,
    // scissor or stencil test (empty space is rejected in the fragment stage), filled polygons, every colour
    // channel written, depth clamp so proxies beyond the far plane still rasterize, the proxy mesh bound.
    // Its end leaves depth clamp off and framebuffer 0 bound; the frame's StateGuard gives the host its own
    // state back.
    class Pass {
    public:
        Pass(const ProxyMesh& mesh, const std::string& label, glm::ivec2 size);
        ~Pass();
        Pass(const Pass&) = delete;
        Pass& operator=(const Pass&) = delete;
        GLuint framebuffer() const { return mFramebuffer.id(); }
        // Draws `instances` proxies (instance i = VPL i of the draw), with the screen quad or without it.
        enum class Quad { Without, With };
        void draw(GLsizei instances, Quad quad) const;

    private:
        const ProxyMesh& mMesh;
        gl::VertexArray mVertexArray;
        gl::Framebuffer mFramebuffer;
    };

private:
    gl::Buffer mVertices, mIndices;
    std::string mLabel;
    GLsizei mProxyIndexCount = 0, mQuadIndexCount = 0;
    float mInradius = 1.0f;
};

// The uniforms of slc_proxy.vert, which every program drawing the proxy shares.
struct ProxyUniforms {
    explicit ProxyUniforms(const gl::Program& p)
        : classProj(p, "classProj"), bound(p, "bound"), classIndex(p, "classIndex"), kind(p, "kind"),
          vplBase(p, "vplBase"), chunkStart(p, "chunkStart") {}
    gl::Uniform<glm::mat4> classProj;  // the class's jittered projection onto its sub-image or cluster grid
    gl::Uniform<GLint> bound;          // SLC_BOUND_*
    gl::Uniform<GLuint> classIndex;    // the class drawn
    gl::Uniform<GLuint> kind;          // SLC_KIND_*
    gl::Uniform<GLuint> vplBase;       // first VPL of the draw in the VPL buffer
    gl::Uniform<GLuint> chunkStart;    // class-local index of instance 0
};

// Clip-space map from the full frame onto class (sx, sy)'s grid of `grid` cells, each cell covering `cell`
// sub-image pixels (cell = 1: the sub-image itself, sample points at the class's pixel centres; cell = T:
// the cluster tiles, each covering the screen rectangle of its T × T sub-image pixels), for a frame of
// `frameSize` pixels with K = `interleave`.
glm::mat4 classProjection(const glm::mat4& proj, glm::ivec2 frameSize, int interleave, int sx, int sy, glm::ivec2 grid,
                          int cell);

}  // namespace slc::detail
