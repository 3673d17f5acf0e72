#include "proxy_mesh.h"

#include "state_guard.h"

#include <slc/shared.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace slc::detail {

ProxyMesh::ProxyMesh(const std::string& label) {
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    std::vector<glm::vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    const std::vector<std::uint32_t> f = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                          4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                                          6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
    for (glm::vec3& p : v) p = glm::normalize(p);
    std::vector<std::uint32_t> subdivided;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const auto key = std::minmax(a, b);
        if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
        v.push_back(glm::normalize(v[a] + v[b]));
        return midpoints[key] = std::uint32_t(v.size() - 1);
    };
    for (std::size_t i = 0; i < f.size(); i += 3) {
        const std::uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
        const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
        subdivided.insert(subdivided.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    // Inradius: the smallest distance from the centre to a face plane; scaling by its inverse puts every
    // face outside the unit sphere.
    float inradius = 1.0f;
    for (std::size_t i = 0; i < subdivided.size(); i += 3) {
        const glm::vec3 a = v[subdivided[i]], b = v[subdivided[i + 1]], c = v[subdivided[i + 2]];
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        inradius = std::min(inradius, glm::dot(n, a));
    }
    std::vector<glm::vec4> vertices;
    for (const glm::vec3& p : v) vertices.emplace_back(p / inradius, 0.0f);
    // The screen quad: NDC corners in two triangles that wind clockwise as seen, like a proxy's back
    // faces, since splat culls front faces.
    const std::uint32_t q = std::uint32_t(vertices.size());
    for (const glm::vec2 corner : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
        vertices.emplace_back(corner, 0.0f, 1.0f);
    mProxyIndexCount = GLsizei(subdivided.size());
    subdivided.insert(subdivided.end(), {q, q + 2, q + 1, q, q + 3, q + 2});
    mQuadIndexCount = GLsizei(subdivided.size()) - mProxyIndexCount;
    mInradius = inradius;
    mVertices = gl::Buffer(label + "/proxy vertices", vertices.size() * sizeof(glm::vec4), vertices.data(), 0);
    mIndices = gl::Buffer(label + "/proxy indices", subdivided.size() * sizeof(std::uint32_t), subdivided.data(), 0);
    mLabel = label;
}

ProxyMesh::Pass::Pass(const ProxyMesh& mesh, const std::string& label, glm::ivec2 size)
    : mMesh(mesh), mVertexArray(mesh.mLabel + "/proxy mesh"), mFramebuffer(label) {
    const GLuint position = GLuint(shared::SLC_LOCATION_PROXY_POSITION);
    glVertexArrayVertexBuffer(mVertexArray.id(), 0, mesh.mVertices.id(), 0, sizeof(glm::vec4));
    glVertexArrayElementBuffer(mVertexArray.id(), mesh.mIndices.id());
    glEnableVertexArrayAttrib(mVertexArray.id(), position);
    glVertexArrayAttribFormat(mVertexArray.id(), position, 4, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(mVertexArray.id(), position, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, mFramebuffer.id());
    glViewport(0, 0, size.x, size.y);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_RASTERIZER_DISCARD);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_CLAMP);
    setRasterPassState();
    glBindVertexArray(mVertexArray.id());
}

ProxyMesh::Pass::~Pass() {
    glDisable(GL_DEPTH_CLAMP);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindVertexArray(0);
}

void ProxyMesh::Pass::draw(GLsizei instances, Quad quad) const {
    const GLsizei count = mMesh.mProxyIndexCount + (quad == Quad::With ? mMesh.mQuadIndexCount : 0);
    glDrawElementsInstanced(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr, instances);
}

glm::mat4 classProjection(const glm::mat4& proj, glm::ivec2 frameSize, int k, int sx, int sy, glm::ivec2 grid,
                          int cell) {
    const glm::vec2 size(frameSize);
    glm::vec2 scale, offset;
    const glm::ivec2 s(sx, sy);
    for (int i = 0; i < 2; ++i) {
        const float span = float(k * cell) * float(grid[i]);  // screen pixels the grid covers
        scale[i] = size[i] / span;
        // cell = 1: pixel centre K·i + s + 0.5 ↦ cell centre i + 0.5; cell = T: screen K·T·u + s ↦ cell edge u.
        const float shift = cell == 1 ? float(s[i]) + 0.5f - 0.5f * float(k) : float(s[i]);
        offset[i] = (size[i] - 2.0f * shift) / span - 1.0f;
    }
    glm::mat4 jitter(1.0f);
    jitter[0][0] = scale.x;
    jitter[1][1] = scale.y;
    jitter[3][0] = offset.x;
    jitter[3][1] = offset.y;
    return jitter * proj;
}

}  // namespace slc::detail
