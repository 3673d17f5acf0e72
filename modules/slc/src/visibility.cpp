#include "visibility.h"

#include "bvh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace slc::detail {

namespace {

std::string meshName(std::size_t mesh) { return "FrameInputs::geometry.meshes[" + std::to_string(mesh) + "]"; }

// Reads `bytes` bytes at `offset` of the host's buffer `name`, after checking that it is a buffer and
// holds them.
std::vector<unsigned char> readHostBuffer(GLuint name, std::size_t offset, std::size_t bytes, const std::string& what) {
    if (name == 0 || !glIsBuffer(name))
        throw std::invalid_argument(what + " is " + std::to_string(name) + ", no GL buffer");
    GLint64 size = 0;
    GLint mapped = GL_FALSE;
    glGetNamedBufferParameteri64v(name, GL_BUFFER_SIZE, &size);
    glGetNamedBufferParameteriv(name, GL_BUFFER_MAPPED, &mapped);
    if (mapped) throw std::invalid_argument(what + " is mapped: unmap it before render() reads the geometry");
    if (offset > std::size_t(size) || bytes > std::size_t(size) - offset)
        throw std::invalid_argument(what + ": " + std::to_string(bytes) + " bytes at offset " + std::to_string(offset) +
                                    " pass the buffer's end (" + std::to_string(size) + " bytes)");
    std::vector<unsigned char> out(bytes);
    if (bytes) glGetNamedBufferSubData(name, GLintptr(offset), GLsizeiptr(bytes), out.data());
    return out;
}

bool usable(const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
           std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) <= shared::SLC_MAX_RANGE;
}

// The mesh's triangles in world space, appended to `out` (the unusable ones counted in `skipped`);
// `primitive` numbers every triangle the host passed, in order.
void appendMesh(const GeometryMesh& m, std::size_t index, std::vector<BvhTriangle>& out, std::size_t& skipped,
                std::uint32_t& primitive) {
    const std::string name = meshName(index);
    const std::size_t stride = m.positionStride ? m.positionStride : 3 * sizeof(float);
    if (stride < 3 * sizeof(float))
        throw std::invalid_argument(name + ".positionStride is " + std::to_string(stride) +
                                    ": a position takes 12 bytes");
    const std::size_t positionBytes = m.vertexCount ? std::size_t(m.vertexCount - 1) * stride + 3 * sizeof(float) : 0;
    const std::vector<unsigned char> vertices =
        readHostBuffer(m.positions, m.positionOffset, positionBytes, name + ".positions");
    std::vector<std::uint32_t> indices;
    if (m.indices) {
        if (m.indexCount % 3 != 0)
            throw std::invalid_argument(name + ".indexCount is " + std::to_string(m.indexCount) +
                                        ", not three a triangle");
        const std::size_t width = m.indexType == IndexType::UInt16 ? 2 : 4;
        const std::vector<unsigned char> raw =
            readHostBuffer(m.indices, m.indexOffset, std::size_t(m.indexCount) * width, name + ".indices");
        indices.resize(m.indexCount);
        for (std::size_t i = 0; i < indices.size(); ++i) {
            if (width == 2) {
                std::uint16_t v;
                std::memcpy(&v, raw.data() + 2 * i, 2);
                indices[i] = v;
            } else {
                std::memcpy(&indices[i], raw.data() + 4 * i, 4);
            }
            if (indices[i] >= m.vertexCount)
                throw std::invalid_argument(name + ": index " + std::to_string(i) + " is " +
                                            std::to_string(indices[i]) + ", past its " + std::to_string(m.vertexCount) +
                                            " vertices");
        }
    } else {
        if (m.vertexCount % 3 != 0)
            throw std::invalid_argument(name + ".vertexCount is " + std::to_string(m.vertexCount) +
                                        " without indices: not three vertices a triangle");
        indices.resize(m.vertexCount);
        for (std::uint32_t i = 0; i < m.vertexCount; ++i) indices[i] = i;
    }
    auto position = [&](std::uint32_t v) {
        glm::vec3 p;
        std::memcpy(&p, vertices.data() + std::size_t(v) * stride, sizeof(p));
        return p;
    };
    const std::vector<glm::mat4> identity{glm::mat4(1.0f)};
    for (const glm::mat4& transform : m.instances.empty() ? identity : m.instances) {
        for (std::size_t t = 0; t + 2 < indices.size(); t += 3, ++primitive) {
            BvhTriangle tri;
            tri.a = glm::vec3(transform * glm::vec4(position(indices[t]), 1.0f));
            tri.b = glm::vec3(transform * glm::vec4(position(indices[t + 1]), 1.0f));
            tri.c = glm::vec3(transform * glm::vec4(position(indices[t + 2]), 1.0f));
            tri.primitive = primitive;
            tri.asksHook = !m.opaque;
            const glm::dvec3 n =
                glm::cross(glm::dvec3(tri.b) - glm::dvec3(tri.a), glm::dvec3(tri.c) - glm::dvec3(tri.a));
            if (!usable(tri.a) || !usable(tri.b) || !usable(tri.c) || !(glm::dot(n, n) > 0.0)) {
                ++skipped;
                continue;
            }
            out.push_back(tri);
        }
    }
}

}  // namespace

void SceneBvh::prepare(const Geometry& geometry, const std::string& label) {
    mStats.enabled = true;
    mStats.rebuilt = false;
    if (mBuilt && geometry.version != 0 && geometry.version == mStats.version) return;
    const auto start = std::chrono::steady_clock::now();
    if (geometry.meshes.empty())
        throw std::invalid_argument(
            "Settings::visibility is exact, but FrameInputs::geometry has no meshes: pass the "
            "scene's triangles, or set visibility off");
    std::size_t total = 0;
    for (std::size_t i = 0; i < geometry.meshes.size(); ++i) {
        const GeometryMesh& m = geometry.meshes[i];
        const std::size_t triangles = (m.indices ? m.indexCount : m.vertexCount) / 3;
        total += triangles * std::max<std::size_t>(1, m.instances.size());
        if (total > kMaxGeometryTriangles)
            throw std::invalid_argument("FrameInputs::geometry: more than kMaxGeometryTriangles (" +
                                        std::to_string(kMaxGeometryTriangles) + ") triangles by " + meshName(i));
    }
    std::vector<BvhTriangle> triangles;
    triangles.reserve(total);
    std::size_t skipped = 0;
    std::uint32_t primitive = 0;
    for (std::size_t i = 0; i < geometry.meshes.size(); ++i)
        appendMesh(geometry.meshes[i], i, triangles, skipped, primitive);
    Bvh bvh = buildBvh(std::move(triangles));
    if (bvh.nodes.empty()) {
        // Nothing occludes: one leaf over one degenerate triangle, which no ray hits (det = 0).
        bvh.nodes = {glm::vec4(0.0f, 0.0f, 0.0f, glm::uintBitsToFloat(0u)),
                     glm::vec4(0.0f, 0.0f, 0.0f, glm::uintBitsToFloat(1u))};
        bvh.triangles.assign(std::size_t(shared::SLC_BVH_TRIANGLE_TEXELS), glm::vec4(0.0f));
    }
    const std::size_t maxTexels = gl::maxTextureBufferTexels();
    if (bvh.triangles.size() > maxTexels || bvh.nodes.size() > maxTexels)
        throw std::invalid_argument("FrameInputs::geometry: the BVH's " + std::to_string(bvh.triangles.size()) +
                                    " triangle texels pass this driver's GL_MAX_TEXTURE_BUFFER_SIZE (" +
                                    std::to_string(maxTexels) + ")");
    mNodes = gl::Buffer(label + "/BVH nodes", bvh.nodes.size() * sizeof(glm::vec4), bvh.nodes.data(), 0);
    mTriangles =
        gl::Buffer(label + "/BVH triangles", bvh.triangles.size() * sizeof(glm::vec4), bvh.triangles.data(), 0);
    mNodeTexels = gl::BufferTexture(label + "/BVH node texels", GL_RGBA32F, mNodes);
    mTriangleTexels = gl::BufferTexture(label + "/BVH triangle texels", GL_RGBA32F, mTriangles);
    mLargestCoordinate = std::max({std::abs(bvh.lo.x), std::abs(bvh.lo.y), std::abs(bvh.lo.z), std::abs(bvh.hi.x),
                                   std::abs(bvh.hi.y), std::abs(bvh.hi.z)});
    mDiagonal = float(glm::length(glm::dvec3(bvh.hi) - glm::dvec3(bvh.lo)));
    mBuilt = true;
    mStats.rebuilt = true;
    mStats.version = geometry.version;
    mStats.triangles = primitive - skipped;
    mStats.skippedTriangles = skipped;
    mStats.nodes = bvh.nodeCount();
    mStats.depth = bvh.depth;
    mStats.bytes = mNodes.size() + mTriangles.size();
    mStats.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

void SceneBvh::bind() const {
    glBindTextureUnit(GLuint(shared::SLC_UNIT_BVH_NODES), mNodeTexels.id());
    glBindTextureUnit(GLuint(shared::SLC_UNIT_BVH_TRIANGLES), mTriangleTexels.id());
}

float SceneBvh::epsilon(float relative) const {
    const float ulps = shared::SLC_VISIBILITY_ULPS * mLargestCoordinate * std::ldexp(1.0f, -23);
    return std::max(relative * mDiagonal, ulps);
}

void SceneBvh::release() {
    if (mStats.enabled) *this = SceneBvh();  // frames without visibility find nothing to give back
}

}  // namespace slc::detail
