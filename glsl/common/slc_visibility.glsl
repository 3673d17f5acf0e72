// VPL-to-receiver visibility (Settings::visibility): the shadow ray's convention, the BVH's texel layout
// and the two exact tests every traversal makes (a ray against a box, a ray against a triangle).
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>, so the BVH builder (modules/slc/src/bvh.cpp), its CPU tests and every shading pass use the
// same layout and the same tests. The traversal itself is GLSL (slc/slc_visibility.glsl).
#ifndef SLC_VISIBILITY_GLSL
#define SLC_VISIBILITY_GLSL

#include "common/slc_abi.glsl"

// ---- the BVH's layout (two buffer textures, RGBA32F) ----
// Node i is texels 2i and 2i + 1 of the node buffer:
//   [2i]     xyz = the box's lower corner, w = uintBitsToFloat(first): an inner node's first child (its
//            second is first + 1), a leaf's first triangle
//   [2i + 1] xyz = the box's upper corner, w = uintBitsToFloat(count): 0 for an inner node, else the leaf's
//            triangles [first, first + count)
// Triangle j is texels 3j .. 3j + 2 of the triangle buffer: its world-space vertices a, b, c in xyz; a's w
// holds uintBitsToFloat(primitive), the host's triangle index (FrameInputs::geometry: meshes in order, each
// mesh's triangles in index order, each instance after the last), for the occlusion hook; b's w is 1 where a
// hit asks the hook, 0 where the triangle blocks without asking (GeometryMesh::opaque).
// Node 0 is the root. The builder keeps every leaf at depth < SLC_BVH_MAX_DEPTH, so the any-hit traversal's
// stack (one entry per level) never overflows.
const int SLC_BVH_NODE_TEXELS = 2;
const int SLC_BVH_TRIANGLE_TEXELS = 3;
const int SLC_BVH_MAX_DEPTH = 64;
// The builder's leaves hold at most this many triangles.
const int SLC_BVH_LEAF_TRIANGLES = 4;

// ---- the shadow ray ----
// A ray from receiver x (normal n_x) to a VPL at x_v (normal n_v) starts at x + ε·n_x and ends at
// x_v + ε·n_v, shortened by ε: the segment o + t·d, d = (x_v + ε n_v) − o, for t ∈ (0, tMax) with
// tMax = 1 − ε/|d| (no segment when |d| ≤ ε). Any triangle hit inside it occludes. ε =
// max(ε_rel · the scene's bounding-box diagonal, SLC_VISIBILITY_ULPS ulps of its largest coordinate)
// (Settings::visibilityEpsilon is ε_rel; SlcFrameUniforms::visibilityEpsilon holds ε), so a flat floor
// never shadows itself and a receiver in a corner still sees its neighbour walls' VPLs.
const float SLC_VISIBILITY_DEFAULT_EPSILON = 1.0e-4f;
const float SLC_VISIBILITY_ULPS = 8.0f;
struct SlcShadowRay {
    vec3 origin;
    vec3 direction;  // not unit: the segment's whole length
    float tMax;      // ≤ 1; 0 = no segment
};
SLC_FN SlcShadowRay slcShadowRay(vec3 x, vec3 nx, vec3 xv, vec3 nv, float epsilon) {
    SlcShadowRay ray;
    precise vec3 origin = x + epsilon * nx;
    precise vec3 direction = (xv + epsilon * nv) - origin;
    precise float len = sqrt(dot(direction, direction));
    ray.origin = origin;
    ray.direction = direction;
    ray.tMax = len > epsilon ? 1.0f - epsilon / len : 0.0f;
    return ray;
}

// ---- stochastic shadow rays (Visibility::Rays) ----
// A second roulette after the culling one: a VPL whose contribution c (max over colour of its E term, or
// π times its L_s term where that is larger: what the receiver's radiance ρ/π·E + L_s gains, in E's units)
// passed the first is traced with probability q = min(1, c / τ) and then adds V·c / q, so E and L_s stay
// unbiased for the visible sum. τ = Settings::visibilityRayThreshold · δ (SlcFrameUniforms::
// visibilityThreshold), the same in every method. Its number comes from a stream of its own, keyed on the
// seed (so the frame: accumulation advances it), the full-resolution pixel, and the VPL's id (its kind and
// site), never on a list position, so every method makes the same decision.
const uint SLC_SHADOW_RAY_STREAM = 0x68e31da4u;
SLC_FN float slcShadowRayNumber(uint seed, uint pixelX, uint pixelY, uint vplId) {
    return slcUnitFloat(slcHash2(slcHash2(seed ^ SLC_SHADOW_RAY_STREAM, vplId), pixelX | (pixelY << 16u)));
}
// Traced iff u·τ < c, i.e. u < q (no division); the weight 1/q is τ / c where c < τ.
SLC_FN bool slcShadowRayTraced(float u, float contribution, float threshold) {
    precise float scaled = u * threshold;
    return scaled < contribution;
}
SLC_FN float slcShadowRayWeight(float contribution, float threshold) {
    return contribution >= threshold ? 1.0f : threshold / contribution;
}

// The ray's slab test needs 1/d per axis; a zero component becomes 1/(±1e-30), finite, so that no
// 0 · inf makes a NaN (the slab is then [−huge, huge] or empty, as the limit is).
SLC_FN vec3 slcRayInverse(vec3 d) {
    return vec3(1.0f / (d.x != 0.0f ? d.x : 1.0e-30f), 1.0f / (d.y != 0.0f ? d.y : 1.0e-30f),
                1.0f / (d.z != 0.0f ? d.z : 1.0e-30f));
}
// Whether the segment (0, tMax) of the ray meets the box [lo, hi]. Conservative against rounding: the far
// distance is widened by SLC_BVH_SLAB_WIDEN (a few ulps, Ize's robust slab test), so a box is never missed
// where the triangle test inside it would hit.
const float SLC_BVH_SLAB_WIDEN = 1.0000004f;
SLC_FN bool slcRayHitsBox(vec3 origin, vec3 inverse, float tMax, vec3 lo, vec3 hi) {
    precise vec3 t0 = (lo - origin) * inverse;
    precise vec3 t1 = (hi - origin) * inverse;
    precise vec3 near = min(t0, t1);
    precise vec3 far = max(t0, t1);
    precise float enter = max(max(near.x, near.y), max(near.z, 0.0f));
    precise float leave = min(min(far.x, far.y), min(far.z, tMax)) * SLC_BVH_SLAB_WIDEN;
    return enter <= leave;
}

// The watertight ray–triangle test (Woop, Benthin and Wald, JCGT 2013): the ray's axes permuted so that z
// is its largest, the triangle sheared into the ray's space, three edge functions; a ray through an edge
// or a vertex hits at least one of the triangles that share it, so no shadow ray slips between two
// triangles of a closed wall. The permutation and shear depend on the ray only (slcWatertightRay, once a
// ray); `precise` keeps a fragment and a compute invocation rounding alike.
struct SlcWatertightRay {
    vec3 origin;
    int kx, ky, kz;
    vec3 shear;  // S_x, S_y, S_z
    float tMax;
};
SLC_FN SlcWatertightRay slcWatertightRay(SlcShadowRay ray) {
    SlcWatertightRay w;
    w.origin = ray.origin;
    w.tMax = ray.tMax;
    vec3 a = abs(ray.direction);
    w.kz = a.x >= a.y ? (a.x >= a.z ? 0 : 2) : (a.y >= a.z ? 1 : 2);
    w.kx = w.kz == 2 ? 0 : w.kz + 1;
    w.ky = w.kx == 2 ? 0 : w.kx + 1;
    if (ray.direction[w.kz] < 0.0f) {  // keep the winding
        int swap = w.kx;
        w.kx = w.ky;
        w.ky = swap;
    }
    precise float dz = ray.direction[w.kz];
    w.shear = vec3(ray.direction[w.kx] / dz, ray.direction[w.ky] / dz, 1.0f / dz);
    return w;
}
// The hit of a triangle: whether the segment (0, tMax) crosses it, and where (barycentrics of b and c),
// for the occlusion hook.
struct SlcTriangleHit {
    bool hit;
    vec2 barycentrics;
};
SLC_FN SlcTriangleHit slcRayHitsTriangle(SlcWatertightRay r, vec3 a, vec3 b, vec3 c) {
    SlcTriangleHit result;
    result.hit = false;
    result.barycentrics = vec2(0.0f);
    precise vec3 A = a - r.origin;
    precise vec3 B = b - r.origin;
    precise vec3 C = c - r.origin;
    precise float ax = A[r.kx] - r.shear.x * A[r.kz];
    precise float ay = A[r.ky] - r.shear.y * A[r.kz];
    precise float bx = B[r.kx] - r.shear.x * B[r.kz];
    precise float by = B[r.ky] - r.shear.y * B[r.kz];
    precise float cx = C[r.kx] - r.shear.x * C[r.kz];
    precise float cy = C[r.ky] - r.shear.y * C[r.kz];
    precise float u = cx * by - cy * bx;
    precise float v = ax * cy - ay * cx;
    precise float w = bx * ay - by * ax;
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return result;
    precise float det = u + v + w;
    if (det == 0.0f) return result;  // the ray lies in the triangle's plane: it grazes, it does not cross
    precise float az = r.shear.z * A[r.kz];
    precise float bz = r.shear.z * B[r.kz];
    precise float cz = r.shear.z * C[r.kz];
    precise float t = u * az + v * bz + w * cz;  // the hit's distance times det
    bool inside = det > 0.0f ? (t > 0.0f && t < r.tMax * det) : (t < 0.0f && t > r.tMax * det);
    if (!inside) return result;
    result.hit = true;
    result.barycentrics = vec2(v / det, w / det);
    return result;
}

#endif  // SLC_VISIBILITY_GLSL
