// The BVH over the host's triangles that visibility's shadow rays walk (Settings::visibility).
//
// Built on the CPU: the host's triangles come back from its GL buffers once per geometry version, and a
// binned SAH build of a scene the size of Sponza (262 k triangles) takes a fraction of a second there,
// against a GPU LBVH's lower tree quality (more nodes visited per ray, which every frame pays for). The
// result is uploaded as two buffer textures (layout in glsl/common/slc_visibility.glsl):
//
//   nodes      RGBA32F × 2 per node:     [lo.xyz | first]  [hi.xyz | count]      node 0 = the root
//   triangles  RGBA32F × 3 per triangle: [a.xyz | primitive]  [b.xyz | asks the hook: 1, else 0]  [c.xyz | -]
//              in leaf order
//
// GPU-free (CPU tests build and walk it).
#pragma once

#include <slc/shared.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace slc::detail {

struct BvhTriangle {
    glm::vec3 a, b, c;
    std::uint32_t primitive = 0;  // the host's triangle index (the occlusion hook's `primitive`)
    bool asksHook = true;         // a hit asks the occlusion hook (GeometryMesh::opaque false)
};

struct Bvh {
    std::vector<glm::vec4> nodes;      // SLC_BVH_NODE_TEXELS texels per node
    std::vector<glm::vec4> triangles;  // SLC_BVH_TRIANGLE_TEXELS texels per triangle
    glm::vec3 lo{0.0f}, hi{0.0f};      // the scene's bounds (the root's box)
    int depth = 0;                     // the deepest leaf's level (root = 0), < SLC_BVH_MAX_DEPTH
    std::size_t nodeCount() const { return nodes.size() / std::size_t(shared::SLC_BVH_NODE_TEXELS); }
    std::size_t triangleCount() const { return triangles.size() / std::size_t(shared::SLC_BVH_TRIANGLE_TEXELS); }
};

// Binned SAH over the triangles' centroids, at most SLC_BVH_LEAF_TRIANGLES per leaf; past depth
// kBvhSahDepth, and where no plane separates the centroids, a node halves by count, so every leaf stays
// within SLC_BVH_MAX_DEPTH (24 + 32 levels) for any number of triangles up to 2^32. The triangles must be finite (the caller drops
// the others). No triangles: an empty BVH (no nodes).
constexpr int kBvhSahDepth = 24;
Bvh buildBvh(std::vector<BvhTriangle> triangles);

// The any-hit walk of the shaders (slc/slc_visibility.glsl) in C++, for tests: whether any triangle
// crosses the ray's segment.
bool bvhOccluded(const Bvh& bvh, const shared::SlcShadowRay& ray);

}  // namespace slc::detail
