// Visibility's geometry (Settings::visibility = Exact): the host's triangles, read back from its GL buffers
// (FrameInputs::geometry), checked, transformed to world space and built into the BVH that the shading
// passes' shadow rays walk (bvh.h; the traversal in glsl/slc/slc_visibility.glsl).
//
//   host buffers ─► read back (per mesh, per instance) ─► finite, non-degenerate triangles ─► buildBvh
//        ─► nodes (RGBA32F buffer texture, SLC_UNIT_BVH_NODES), triangles (SLC_UNIT_BVH_TRIANGLES)
//
// Rebuilt only when FrameInputs::geometry.version changes (every frame while it is 0). The context keeps
// one; its memory is the two buffers (VisibilityStats::bytes).
#pragma once

#include <slc/slc.h>

#include <glkit/gl.h>

#include <string>

namespace slc::detail {

class SceneBvh {
public:
    // Builds the BVH for this frame's geometry unless the one it holds came from the same non-zero
    // version. Throws std::invalid_argument naming the mesh and what is wrong with it (a name that is no
    // buffer, a range past the buffer's end, an index past vertexCount, a limit passed).
    void prepare(const Geometry& geometry, const std::string& label);
    // Binds the nodes and triangles at SLC_UNIT_BVH_NODES and SLC_UNIT_BVH_TRIANGLES.
    void bind() const;
    // The shadow ray's ε in world units for relative ε_rel (common/slc_visibility.glsl's convention).
    float epsilon(float relative) const;
    // What the last prepare() did and holds (VisibilityStats, less epsilon).
    const VisibilityStats& stats() const { return mStats; }
    // Forget the BVH (a frame with visibility off needs none).
    void release();

private:
    gl::Buffer mNodes, mTriangles;
    gl::BufferTexture mNodeTexels, mTriangleTexels;
    VisibilityStats mStats;
    bool mBuilt = false;
    float mLargestCoordinate = 0.0f, mDiagonal = 0.0f;
};

}  // namespace slc::detail
