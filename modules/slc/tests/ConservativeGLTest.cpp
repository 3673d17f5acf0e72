// GL test of the conservative rasterization used by `clustered`: for random small, thin and large
// triangles, the coverage the geometry-shader emulation produces (before the exact tile clipping) contains
// the exact coverage computed here on the CPU at the same grid: no cell is missed. The overshoot is reported.
#include "hand_built_inputs.h"

#include "technique.h"

#include <glkit/shader.h>
#include <slc/shared.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using slctest::GLTest;
class ConservativeGLTest : public GLTest {};

// Feeds view-space triangles straight to the module's conservative stage.
const char* kTriangleVertex = R"(
#include "common/slc_shared.glsl"
layout(location = SLC_LOCATION_PROXY_POSITION) in vec3 inPosition;
uniform mat4 classProj;
flat out uint vplIndex;
out vec3 viewPosition;
void main() {
    vplIndex = 0u;
    viewPosition = inPosition;
    gl_Position = classProj * vec4(inPosition, 1.0);
}
)";

// Exact overlap of a 2D triangle and an axis-aligned rectangle (separating axes: the box's two, the
// triangle's three edge normals).
bool overlaps(const glm::vec2 t[3], glm::vec2 lo, glm::vec2 hi) {
    glm::vec2 tmin = glm::min(t[0], glm::min(t[1], t[2])), tmax = glm::max(t[0], glm::max(t[1], t[2]));
    if (tmin.x > hi.x || tmax.x < lo.x || tmin.y > hi.y || tmax.y < lo.y) return false;
    const glm::vec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
    for (int i = 0; i < 3; ++i) {
        const glm::vec2 e = t[(i + 1) % 3] - t[i];
        const glm::vec2 n(-e.y, e.x);
        const float side = glm::dot(n, t[(i + 2) % 3] - t[i]);
        if (side == 0.0f) return false;  // degenerate
        bool allOutside = true;
        for (const glm::vec2& c : corners) allOutside = allOutside && glm::dot(n, c - t[i]) * side < 0.0f;
        if (allOutside) return false;
    }
    return true;
}

TEST_F(ConservativeGLTest, EmulatedCoverageContainsExactCoverage) {
    slc::ShaderLibrary library = slctest::moduleLibrary();
    library.add("tests/triangle.vert", kTriangleVertex);
    const slc::gl::Program& program = library.program(
        slc::ProgramDesc::rasterStages("tests/triangle.vert", "slc/clustered/slc_cluster_assign.frag", "coverage test")
            .withGeometryStage("slc/clustered/slc_conservative.geom")
            .define("SLC_CONSERVATIVE_GS", 1)
            .define("SLC_COVERAGE_TEST", 1));
    const glm::ivec2 grid(24, 16);
    const glm::mat4 proj = glm::perspective(1.0f, float(grid.x) / float(grid.y), 0.1f, 100.0f);
    slc::gl::Buffer coverage("coverage", std::size_t(grid.x * grid.y) * 4);
    slc::gl::Buffer vertices("triangle", 3 * sizeof(glm::vec3));
    slc::gl::VertexArray vao("triangle vao");
    glVertexArrayVertexBuffer(vao.id(), 0, vertices.id(), 0, sizeof(glm::vec3));
    const GLuint position = GLuint(slc::shared::SLC_LOCATION_PROXY_POSITION);
    glEnableVertexArrayAttrib(vao.id(), position);
    glVertexArrayAttribFormat(vao.id(), position, 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao.id(), position, 0);
    slc::gl::Framebuffer fbo("coverage grid");
    glNamedFramebufferParameteri(fbo.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, grid.x);
    glNamedFramebufferParameteri(fbo.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, grid.y);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glViewport(0, 0, grid.x, grid.y);
    glUseProgram(program.id());
    glUniformMatrix4fv(program.uniform("classProj"), 1, GL_FALSE, glm::value_ptr(proj));
    slc::shared::SlcFrameUniforms frame{};
    frame.tileGrid = grid;
    frame.clusterHalfCell = {1.0f / float(grid.x), 1.0f / float(grid.y)};
    slc::gl::Buffer frameBlock("frame uniforms", sizeof(frame), &frame);
    glBindBufferBase(GL_UNIFORM_BUFFER, slc::shared::SLC_BINDING_FRAME, frameBlock.id());
    glUniform1ui(program.uniform("entryBase"), 0u);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, slc::shared::SLC_BINDING_CLUSTER_ENTRIES, coverage.id());
    glBindVertexArray(vao.id());

    std::mt19937 rng(2024);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    long exact = 0, emulated = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        // A third small (under a cell), a third thin (long and under a tenth of a cell wide), a third large.
        const float depth = 2.0f + 8.0f * unit(rng);
        const float cellWorld = 2.0f * depth * std::tan(0.5f) / float(grid.y);
        glm::vec3 a(unit(rng) * 2 - 1, unit(rng) * 2 - 1, 0.0f);
        a = glm::vec3(a.x * depth * 0.9f, a.y * depth * 0.6f, -depth);
        glm::vec3 b, c;
        const int kind = trial % 3;
        const float angle = 6.2831853f * unit(rng);
        const glm::vec3 dir(std::cos(angle), std::sin(angle), 0.0f), across(-dir.y, dir.x, 0.0f);
        if (kind == 0) {
            b = a + glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, 0.0f) * cellWorld * 0.7f;
            c = a + glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, 0.0f) * cellWorld * 0.7f;
        } else if (kind == 1) {
            b = a + dir * cellWorld * (3.0f + 8.0f * unit(rng));
            c = a + dir * cellWorld * 2.0f + across * cellWorld * 0.05f * unit(rng);
        } else {
            b = a + glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, unit(rng) - 0.5f) * depth;
            c = a + glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, unit(rng) - 0.5f) * depth;
        }
        const glm::vec3 tri[3] = {a, b, c};
        vertices.upload(tri, sizeof tri);
        coverage.clearToZero();
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
        const auto covered = coverage.downloadAs<std::uint32_t>();
        glm::vec2 ndc[3];
        bool visible = true;
        for (int i = 0; i < 3; ++i) {
            const glm::vec4 clip = proj * glm::vec4(tri[i], 1.0f);
            visible = visible && clip.w > 0.0f;
            ndc[i] = glm::vec2(clip) / clip.w;
        }
        ASSERT_TRUE(visible);
        for (int y = 0; y < grid.y; ++y)
            for (int x = 0; x < grid.x; ++x) {
                const glm::vec2 lo = glm::vec2(x, y) / glm::vec2(grid) * 2.0f - 1.0f;
                const glm::vec2 hi = glm::vec2(x + 1, y + 1) / glm::vec2(grid) * 2.0f - 1.0f;
                const bool inside = overlaps(ndc, lo, hi);
                const bool marked = covered[std::size_t(y * grid.x + x)] != 0;
                exact += inside ? 1 : 0;
                emulated += marked ? 1 : 0;
                if (inside && !marked) {
                    // How deep the triangle reaches into the cell: the overlap of the cell shrunk by `m`.
                    float m = 0.0f;
                    const glm::vec2 cell = hi - lo;
                    while (m < 0.5f && overlaps(ndc, lo + cell * m, hi - cell * m)) m += 1e-4f;
                    std::printf(
                        "missed: trial %d kind %d cell %d,%d, depth %.4f of a cell; tri (%g,%g) (%g,%g) (%g,%g)\n",
                        trial, kind, x, y, m, ndc[0].x, ndc[0].y, ndc[1].x, ndc[1].y, ndc[2].x, ndc[2].y);
                }
                EXPECT_TRUE(marked || !inside)
                    << "trial " << trial << " (kind " << kind << ") missed cell " << x << "," << y;
            }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::printf("exact coverage %ld cells, emulated %ld cells: overshoot %.1f %%\n", exact, emulated,
                100.0 * double(emulated - exact) / double(exact));
    EXPECT_GT(exact, 300);
}

}  // namespace
