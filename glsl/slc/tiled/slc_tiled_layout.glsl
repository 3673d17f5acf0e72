// `tiled`'s own layouts and tests: tile slots and lists, coarse masks, the view-space bound of a VPL
// (SlcCullBound) and its tests against a tile's regions and boxes (docs/derivations.md §3).
// Included by tiled's shaders (before slc/slc_buffers.glsl, whose SLC_USES_CULL_BOUNDS block holds
// SlcCullBound) and by <slc/shared.h>.
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_TILED_LAYOUT_GLSL
#define SLC_TILED_LAYOUT_GLSL

#include "common/slc_shared.glsl"

// `tiled` (method_tiled.cpp) runs as passes without work-group barriers: tile extents (one invocation per
// sub-tile or tile, reduced in registers and stored whole), coarse culling, culling (one invocation per tile), shading (per pixel). Each tile has SLC_TILE_SLOTS
// receiver extents (slots): its SLC_SUB_TILES_PER_SIDE² sub-tiles of ⌈T/4⌉² pixels, row by row (the
// whole tile's extent is their union), then Modified HalfZ's near and far halves (Settings::halfZLists
// only). A tile keeps
// SLC_TILE_LISTS_SUB (its sub-tiles') or SLC_TILE_LISTS_HALFZ (its halves') lists, one bit per VPL of the
// class in the current window of words.
const int SLC_SUB_TILES_PER_SIDE = 4;
const int SLC_SUB_TILES = SLC_SUB_TILES_PER_SIDE * SLC_SUB_TILES_PER_SIDE;
const int SLC_TILE_SLOTS = SLC_SUB_TILES + 2;
// A slot is SLC_TILE_SLOT_WORDS uints, slcOrderedBits of: min and max view depth, min and max slope x,
// min and max slope y of its receivers (slcMakeRegionFromSlopes), then the min and max of their world
// x, y, z (the box slcVplMissesBox tests), then the max of their U(x) = min(S(x), S_k) (float bits: the
// receiver-aware roulette's largest s there; 1 without it). Empty: every min 0xffffffff, max 0.
const int SLC_TILE_SLOT_WORDS = 13;
const int SLC_TILE_SLOT_NEAR = SLC_SUB_TILES;
const int SLC_TILE_LISTS_SUB = SLC_SUB_TILES;
const int SLC_TILE_LISTS_HALFZ = 2;
const int SLC_TILED_GROUP = 64;            // tiled's bounds, coarse, cull, refine passes: invocations per group
// Hierarchical culling (unless Settings::flatCulling): a first pass culls each class's VPLs against coarse
// tiles of SLC_COARSE_TILE × SLC_COARSE_TILE tiles (more where the masks would not fit, see
// FrameUniforms::coarseTile) into one bit per VPL; a tile then tests only its coarse tile's bits.
const int SLC_COARSE_TILE = 4;

// The position in an SLC_PIXEL_GROUP² group of its invocation i in Z (Morton) order: consecutive
// invocations fill 2 × 2, 4 × 2, 4 × 4, ... blocks, so that the 8 lanes of a SIMD block are neighbours
// (on llvmpipe: 4 × 2 pixels, all in one 4 × 4 sub-tile at T = 16) rather than a row of 8.
SLC_FN ivec2 slcZOrderInGroup(uint i) {
    return ivec2(int((i & 1u) | ((i >> 1u) & 2u) | ((i >> 2u) & 4u)), int(((i >> 1u) & 1u) | ((i >> 2u) & 2u) | ((i >> 3u) & 4u)));
}

// Where a receiver pixel sits in `tiled`: its class k, its tile (index within the class sub-image's grid)
// and its sub-tile (0 .. SLC_SUB_TILES-1).
struct SlcTilePixel {
    int k;
    int tile;
    int subTile;
};
// The edge of a sub-tile in sub-image pixels: ⌈T / SLC_SUB_TILES_PER_SIDE⌉ (the last ones of a tile may be
// narrower).
SLC_FN int slcSubTileEdge(int tileSize) { return (tileSize + SLC_SUB_TILES_PER_SIDE - 1) / SLC_SUB_TILES_PER_SIDE; }
SLC_FN SlcTilePixel slcTilePixel(ivec2 pixel, int interleave, int tileSize, ivec2 tileGrid) {
    SlcTilePixel t;
    ivec2 sub = ivec2(pixel.x % interleave, pixel.y % interleave);
    ivec2 local = ivec2(pixel.x / interleave, pixel.y / interleave);
    ivec2 tile = ivec2(local.x / tileSize, local.y / tileSize);
    ivec2 inTile = ivec2(local.x % tileSize, local.y % tileSize);
    int edge = slcSubTileEdge(tileSize);
    t.k = sub.x + interleave * sub.y;
    t.tile = tile.y * tileGrid.x + tile.x;
    t.subTile = (inTile.y / edge) * SLC_SUB_TILES_PER_SIDE + inTile.x / edge;
    return t;
}
// A kind's lists, coarse masks and view-space bounds belong to list owners: a class for diffuse VPLs, a
// glossy group for glossy ones. A group's (K / K_g)² member classes shade the same VPLs, and their tiles
// cover the same part of the screen (K_g pixels apart), so one list per tile and slot serves the pixels of
// all of them, culled once over the union of their receivers (slcOwnerSlotExtent) instead of once per
// member. A kind's owners are numbered o = 0 .. slcListOwners − 1 (a class's index, a group's): its lists
// and view-space bounds sit at o, found by a pixel of class k through slcListOwner, so the lists take
// (K / K_g)² times fewer words for glossy VPLs than per class; its receivers and coarse masks at its class
// (a group's canonical class: slcListOwnerClass). The passes dispatch z = o.
SLC_FN int slcListInterleave(uint kind, int interleave, int glossyInterleave) {
    return kind == SLC_KIND_GLOSSY ? glossyInterleave : interleave;
}
SLC_FN int slcListOwners(uint kind, int interleave, int glossyInterleave) {
    int owners = slcListInterleave(kind, interleave, glossyInterleave);
    return owners * owners;
}
SLC_FN int slcListOwnerClass(uint kind, int owner, int interleave, int glossyInterleave) {
    return slcGroupCanonicalClass(owner, interleave, slcListInterleave(kind, interleave, glossyInterleave));
}
SLC_FN int slcListOwner(uint kind, int k, int interleave, int glossyInterleave) {
    return slcGlossyGroup(k, interleave, slcListInterleave(kind, interleave, glossyInterleave));
}

// A tile's slot (its first word is SLC_TILE_SLOT_WORDS × this) and list word (window-relative).
SLC_FN uint slcTileSlot(int k, int tile, int tiles, int slot) {
    return (uint(k) * uint(tiles) + uint(tile)) * uint(SLC_TILE_SLOTS) + uint(slot);
}
SLC_FN uint slcTileListWord(int k, int tile, int tiles, int list, int lists, uint word, uint windowWords) {
    return ((uint(k) * uint(tiles) + uint(tile)) * uint(lists) + uint(list)) * windowWords + word;
}
// After the lists, each list's summary: bit j of summary word i set when list word 32·i + j is not zero,
// so that a pixel reads only the words that hold VPLs.
SLC_FN uint slcTileSummaryWords(uint windowWords) { return (windowWords + 31u) / 32u; }
SLC_FN uint slcTileSummaryWord(int k, int tile, int tiles, int list, int lists, uint i, uint windowWords, uint classes) {
    uint listWords = classes * uint(tiles) * uint(lists) * windowWords;
    return listWords + slcTileListWord(k, tile, tiles, list, lists, i, slcTileSummaryWords(windowWords));
}
// After the summaries, each list's summary of its summaries: bit j of word i set when summary word 32·i + j
// is not zero (at 2^20 sites and K = 8 a list has 16 summary words, at K = 1 and 65,536 sites 64; a
// pixel's list holds VPLs in a few). The culling and shading programs use them where a list has more
// than one summary word (slcTileSupersUsed: SLC_TILE_SUPERS, a permutation, as the extra loop level
// costs 5 % of a 65,536-site frame that has one).
SLC_FN bool slcTileSupersUsed(uint windowWords) { return slcTileSummaryWords(windowWords) > 1u; }
SLC_FN uint slcTileSuperWords(uint windowWords) { return (slcTileSummaryWords(windowWords) + 31u) / 32u; }
SLC_FN uint slcTileSuperWord(int k, int tile, int tiles, int list, int lists, uint i, uint windowWords, uint classes) {
    uint before = classes * uint(tiles) * uint(lists) * (windowWords + slcTileSummaryWords(windowWords));
    return before + slcTileListWord(k, tile, tiles, list, lists, i, slcTileSuperWords(windowWords));
}

// Where the coarse mask of (class k, coarse tile c, kind) starts in the coarse-mask buffer: bit i of it is
// the class's i-th VPL of that kind (that kind's VPL first + i).
SLC_FN uint slcCoarseMaskOffset(uint k, uint coarse, uint coarseTiles, uint kind, uint maskWords) {
    return ((k * coarseTiles + coarse) * SLC_KIND_COUNT + kind) * maskWords;
}
// Where the view-space bound of list owner o's VPL i (owner-local: its class's, or its group's) sits in
// tiled's bound buffer, which holds one window of VPL words [windowFirst, windowFirst + windowWords) of
// every owner of the kind.
SLC_FN uint slcWindowBoundIndex(uint k, uint i, uint windowFirst, uint windowWords) {
    return k * windowWords * 32u + (i - windowFirst * 32u);
}
// After every mask, their summaries: bit j of summary word i set when mask word 32·i + j has any bit.
SLC_FN uint slcCoarseSummaryOffset(uint k, uint coarse, uint coarseTiles, uint kind, uint maskWords, uint classes) {
    return classes * coarseTiles * SLC_KIND_COUNT * maskWords + slcCoarseMaskOffset(k, coarse, coarseTiles, kind, (maskWords + 31u) / 32u);
}

// What the tile tests grow a bound by (slcGrownSemiAxes): a receiver x that the bound contains is
// reconstructed near its pixel's ray and taken into view space with slcViewRoundingSlack(x) each, the
// bound's centre C with slcViewRoundingSlack(C); |x|₁ ≤ |C|₁ + √3·a, and the a-part (2^-19·a) is far below
// SLC_BOUND_MARGIN. Without it a sub-tile's edge pixel at 10^4 units falls outside the region by an ulp.
SLC_FN float slcTileTestSlack(vec3 c, mat4 view) { return 4.0f * slcViewRoundingSlack(c, view); }

// ---- tile tests (docs/derivations.md §3): one half of a tile's frustum in view space ----
// View space looks down −z; d = −z is the positive view depth. A region is the part of the tile's frustum
// (four side planes through the eye, normals pointing inwards) between depths [d0, d1], with its eight
// corners and their AABB, as Modified HalfZ builds it for each half of a tile.
struct SlcRegion {
    vec4 planes[4];     // xyz = inward unit normal, w = 0 (through the eye)
    vec4 corners[8];    // xyz = view-space corner; 0–3 at d0, 4–7 at d1
    vec4 boxMin;        // xyz = AABB of the corners
    vec4 boxMax;
    vec4 slopes;        // (lo.x, lo.y, hi.x, hi.y): the box of the slopes x/d, y/d of its edge rays
    float d0;
    float d1;
};


// The region between depths d0 ≤ d1 of the frustum whose edges run along four rays from the eye, given
// by their points at depth 1 (in order around the frustum).
SLC_FN SlcRegion slcMakeRegionFromRays(vec3 rays[4], float d0, float d1) {
    SlcRegion region;
    vec3 centre = 0.25f * (rays[0] + rays[1] + rays[2] + rays[3]);
    for (int i = 0; i < 4; ++i) {
        vec3 n = normalize(cross(rays[i], rays[(i + 1) % 4]));
        if (dot(n, centre) < 0.0f) n = -n;
        region.planes[i] = vec4(n, 0.0f);
    }
    region.boxMin = vec4(1.0e30f);
    region.boxMax = vec4(-1.0e30f);
    region.slopes = vec4(min(min(rays[0].x, rays[1].x), min(rays[2].x, rays[3].x)),
                         min(min(rays[0].y, rays[1].y), min(rays[2].y, rays[3].y)),
                         max(max(rays[0].x, rays[1].x), max(rays[2].x, rays[3].x)),
                         max(max(rays[0].y, rays[1].y), max(rays[2].y, rays[3].y)));
    for (int i = 0; i < 8; ++i) {
        vec3 c = rays[i % 4] * (i < 4 ? d0 : d1);
        region.corners[i] = vec4(c, 1.0f);
        region.boxMin = min(region.boxMin, vec4(c, 1.0f));
        region.boxMax = max(region.boxMax, vec4(c, 1.0f));
    }
    region.d0 = d0;
    region.d1 = d1;
    return region;
}

// The region that holds a set of receivers, from their own view-space positions p rather than from their
// pixels: slopes s = (p.x, p.y) / d in [lo, hi] and depths d = −p.z in [d0, d1], as the tiled method's
// depth pass reduces them. Whatever the host's positions are (reconstructed far from the origin, where an
// inverse view-projection puts them many pixels off their pixel's ray, or written by the host), its receivers
// are inside. Widened against rounding: slopes by 2^-20 (relative and absolute), depths by a relative 1e-4.
// The region's boxes alone: its slope box (lo.x, lo.y, hi.x, hi.y) and depths [d0, d1], widened as
// slcMakeRegionFromSlopes widens them (it takes its values from here), for tests that need no more.
struct SlcRegionBoxes {
    vec4 slopes;
    vec2 depths;
};
SLC_FN SlcRegionBoxes slcRegionBoxesFromSlopes(vec2 lo, vec2 hi, float d0, float d1) {
    SlcRegionBoxes r;
    r.slopes = vec4(lo - (abs(lo) + vec2(1.0f)) * (1.0f / 1048576.0f), hi + (abs(hi) + vec2(1.0f)) * (1.0f / 1048576.0f));
    r.depths = vec2(d0 * (1.0f - 1e-4f), d1 * (1.0f + 1e-4f));
    return r;
}
SLC_FN SlcRegion slcMakeRegionFromSlopes(vec2 lo, vec2 hi, float d0, float d1) {
    SlcRegionBoxes boxes = slcRegionBoxesFromSlopes(lo, hi, d0, d1);
    vec3 rays[4];
    rays[0] = vec3(boxes.slopes.x, boxes.slopes.y, -1.0f);
    rays[1] = vec3(boxes.slopes.z, boxes.slopes.y, -1.0f);
    rays[2] = vec3(boxes.slopes.z, boxes.slopes.w, -1.0f);
    rays[3] = vec3(boxes.slopes.x, boxes.slopes.w, -1.0f);
    return slcMakeRegionFromRays(rays, boxes.depths.x, boxes.depths.y);
}

// Float bits whose unsigned order is the floats' order (so a slot's min and max compare as uints).
SLC_FN uint slcOrderedBits(float f) {
    uint b = floatBitsToUint(f);
    return (b & 0x80000000u) != 0u ? ~b : (b | 0x80000000u);
}
SLC_FN float slcFromOrderedBits(uint b) { return uintBitsToFloat((b & 0x80000000u) != 0u ? (b & 0x7fffffffu) : ~b); }

// A VPL's bound in view space as the tile tests use it, made once per frame and VPL (slc_tiled_bounds.comp),
// so that no test transforms or decodes a VPL (std430: 6 × vec4 = 96 bytes):
//   centreA  xyz = centre C of the tested bound (SLC_BOUND_* mode)  w = a: semi-axis along `axisB`
//   axisB    xyz = unit axis (glossy spheroid; (0, 0, 1) for spheres)  w = b: semi-axis across; a > b
//            makes the tests treat it as a spheroid, a = b as a sphere
//            a and b are inflated by SLC_BOUND_MARGIN, then grown by the tile tests' slack (slcGrownSemiAxes)
//   slopes   the slope box (lo.x, lo.y, hi.x, hi.y) of the bound's view-space bounding box, x/d and y/d,
//            widened against rounding; (−SLC_HUGE_SLOPE, SLC_HUGE_SLOPE) where the bound reaches the eye plane
//   depths   x, y = the bound's view depth range −C.z ∓ R_z; z = the tile tests' slack (the coarse test grows
//            the bound by it once more); w unused
//   position xyz = x_v in world space, w = R²·(1 + SLC_BOUND_MARGIN)² for a diffuse VPL with R below
//            SLC_MAX_RANGE (its lobe, slcVplMissesBox), −1 for any other (its tangent plane only)
//   normal   xyz = n_v in world space (decoded, as slcEvaluateVpl uses it), w unused
// Read through a buffer texture (GL_RGBA32UI, as float bits), a bound is SLC_CULL_BOUND_TEXELS texels, one
// per member in this order (slc_buffers.glsl's slcLoadCullBound*; shared.h checks the offsets).
const uint SLC_CULL_BOUND_TEXELS = 6u;
struct SlcCullBound {
    vec4 centreA;
    vec4 axisB;
    vec4 slopes;
    vec4 depths;
    vec4 position;
    vec4 normal;
};
const float SLC_HUGE_SLOPE = 3.0e38f;

// What slcVplMissesBox compares a diffuse VPL's lobe with: R² grown by (1 + SLC_BOUND_MARGIN)², or −1 (no
// lobe test) for a glossy VPL or a range clamped to SLC_MAX_RANGE (the true R may be larger).
SLC_FN float slcLobeReach2(uint kind, float range) {
    float m = 1.0f + SLC_BOUND_MARGIN;
    return kind != SLC_KIND_GLOSSY && range < SLC_MAX_RANGE ? range * range * (m * m) : -1.0f;
}

SLC_FN SlcCullBound slcMakeCullBound(SlcVpl v, mat4 view, int bound) {
    bool stretched = uint(v.positionKind.w) == SLC_KIND_GLOSSY && bound == SLC_BOUND_ELLIPSOID;
    SlcSpheroid tested = slcTestedBound(v, bound);
    float slack = slcTileTestSlack(tested.center, view);
    vec2 ab = slcGrownSemiAxes(tested.a * (1.0f + SLC_BOUND_MARGIN), tested.b * (1.0f + SLC_BOUND_MARGIN), slack);
    vec3 c = vec3(view * vec4(tested.center, 1.0f));
    vec3 w = stretched ? normalize(vec3(view * vec4(tested.axis, 0.0f))) : tested.axis;
    SlcCullBound cb;
    cb.centreA = vec4(c, ab.x);
    cb.axisB = vec4(w, ab.y);
    // The bounding box's half extents sqrt(b² + (a² − b²) w_i²), widened by the rounding of c ± e.
    vec3 e = sqrt(vec3(ab.y * ab.y) + (ab.x * ab.x - ab.y * ab.y) * w * w);
    e = e * (1.0f + 1.0f / 1048576.0f) + vec3((abs(c.x) + abs(c.y) + abs(c.z)) * (1.0f / 1048576.0f));
    float dMin = -c.z - e.z, dMax = -c.z + e.z;
    cb.slopes = vec4(-SLC_HUGE_SLOPE, -SLC_HUGE_SLOPE, SLC_HUGE_SLOPE, SLC_HUGE_SLOPE);
    if (dMin > 0.0f) {
        // x/d over the box: the smallest at x_lo over the depth that makes it smallest, and so on.
        vec2 lo = vec2(c.x - e.x, c.y - e.y), hi = vec2(c.x + e.x, c.y + e.y);
        vec2 sLo = vec2(lo.x / (lo.x >= 0.0f ? dMax : dMin), lo.y / (lo.y >= 0.0f ? dMax : dMin));
        vec2 sHi = vec2(hi.x / (hi.x >= 0.0f ? dMin : dMax), hi.y / (hi.y >= 0.0f ? dMin : dMax));
        cb.slopes = vec4(sLo - abs(sLo) * (1.0f / 1048576.0f), sHi + abs(sHi) * (1.0f / 1048576.0f));
    }
    cb.depths = vec4(dMin, dMax, slack, 0.0f);
    cb.position = vec4(vec3(v.positionKind), slcLobeReach2(uint(v.positionKind.w), v.fluxRange.w));
    cb.normal = vec4(vec3(v.normalSite), 0.0f);
    return cb;
}

// The cull bound of the same VPL for receivers whose largest s is f² times the scale S_k its range was built
// for (f ≤ 1; the receiver-aware roulette, GLOSSY_RECEIVERS.md §3): every bound is homogeneous in r about
// the VPL, so it shrinks about the VPL's view-space position x by f, and a diffuse lobe's R² by f². The
// margin shrinks with it (it is relative); the slack is absolute, so the shrunk semi-axes grow again by it,
// twice: once for the receivers' rounding, as slcMakeCullBound, once for x's own view transform here. The
// slopes and depths stay the larger bound's: every bound contains its VPL, so it contains the shrunk one.
SLC_FN SlcCullBound slcShrunkCullBound(SlcCullBound cb, float f, mat4 view) {
    vec3 x = vec3(view * vec4(vec3(cb.position), 1.0f));
    vec2 ab = slcGrownSemiAxes(f * cb.centreA.w, f * cb.axisB.w, 2.0f * cb.depths.z);
    cb.centreA = vec4(x + f * (vec3(cb.centreA) - x), ab.x);
    cb.axisB.w = ab.y;
    if (cb.position.w >= 0.0f) cb.position.w *= f * f;
    return cb;
}

// ---- a VPL against an axis-aligned box of receivers (world space): its tangent plane and its lobe ----
// Both kinds' intensity is zero where n_v · ω_o ≤ 0 (slcVplIntensity), so a box wholly behind the VPL's
// tangent plane holds no receiver it lights. And a diffuse VPL passes the roulette at x (slcEvaluateVpl)
// only if ξδl² < max_c Φ_c ρ_c cos θ_o / π with cos θ_o = h/l, h = n_v · (x − x_v) the receiver's height
// over the tangent plane: l³ < R²·h with R² = max_c(Φρ)_c / (πδξ), the range squared (slcDiffuseRange).
// Its lobe l ≤ R·sqrt(cos θ_o) is much smaller than its bounding sphere near the tangent plane, so
// receivers on or near the VPL's own plane (a floor's VPLs for the floor's own tiles, where the sphere test
// keeps them all) are out of reach: if the box's nearest point is L away and its greatest height H, no
// receiver in the box passes when L³ ≥ R²·H (and none is lit when H ≤ 0).
// Rounding, as slcEvaluateVpl computes: d = x − x_v, l² (clamped to SLC_MIN_DISTANCE2 only upwards, which
// makes passing harder) and ω_o = d·inversesqrt(l²) err by a few ulps, so its cos θ_o ≤ (h + 4u·|d|₁)/l
// (u = 2^-24) within a relative 2^-18; the test adds 2^-19·D₁ to H (D₁ ≥ |d|₁ over the box, and the
// rounding of H itself) and cb.position.w carries R² grown by (1 + SLC_BOUND_MARGIN)², far more than the
// remaining relative 2^-16. A box that is not finite (a receiver with no finite position) is never missed.
SLC_FN bool slcVplMissesBox(SlcCullBound cb, vec3 lo, vec3 hi) {
    if (!(all(lessThan(abs(lo), vec3(1.0e30f))) && all(lessThan(abs(hi), vec3(1.0e30f))))) return false;
    vec3 x = vec3(cb.position), n = vec3(cb.normal);
    vec3 below = lo - x, above = hi - x;                 // the box relative to the VPL
    vec3 far = max(abs(below), abs(above));
    float height = max(n.x * below.x, n.x * above.x) + max(n.y * below.y, n.y * above.y) +
                   max(n.z * below.z, n.z * above.z);
    height += (far.x + far.y + far.z) * (1.0f / 524288.0f);
    if (height <= 0.0f) return true;
    float r2 = cb.position.w;
    if (!(r2 >= 0.0f)) return false;
    vec3 gap = max(max(below, -above), vec3(0.0f));      // to the box's nearest point
    float l2 = dot(gap, gap) * (1.0f - 1.0f / 1048576.0f);
    return l2 * sqrt(l2) >= r2 * height;
}

// Whether two slope boxes (lo.x, lo.y, hi.x, hi.y) are certainly apart (a NaN keeps them together).
SLC_FN bool slcSlopeBoxesApart(vec4 a, vec4 b) { return a.x > b.z || a.z < b.x || a.y > b.w || a.w < b.y; }

// Can the bound reach the region? First the boxes: slopes and depths (cheap; most pairs of a VPL and a
// tile far apart stop here: slcCullBoundBoxesApart); then (slcCullBoundMeetsRegion), for a sphere, its
// side planes and the region's AABB; for a spheroid (a > b), the support function for the planes and the
// unit-sphere test in the stretched space rotated so that depth planes stay perpendicular to z' (spec
// §3.2): p' = Q·A·(p − c) with A = I/b + (1/a − 1/b) w wᵀ and Q the Householder reflection taking
// u = A⁻¹e_z / R_z to e_z.
SLC_FN bool slcCullBoundBoxesApart(SlcCullBound cb, vec4 slopes, vec2 depths) {
    return slcSlopeBoxesApart(cb.slopes, slopes) || cb.depths.x > depths.y || cb.depths.y < depths.x;
}
SLC_FN bool slcCullBoundMeetsRegion(SlcCullBound cb, SlcRegion region) {
    vec3 c = vec3(cb.centreA);
    if (!(cb.centreA.w > cb.axisB.w)) {
        float radius = cb.centreA.w;
        for (int i = 0; i < 4; ++i)
            if (dot(vec3(region.planes[i]), c) < -radius) return false;
        vec3 below = max(vec3(region.boxMin) - c, vec3(0.0f));
        vec3 above = max(c - vec3(region.boxMax), vec3(0.0f));
        vec3 gap = below + above;
        return dot(gap, gap) <= radius * radius;
    }
    vec3 w = vec3(cb.axisB);
    float a = cb.centreA.w, b = cb.axisB.w;
    float a2 = a * a, b2 = b * b;
    for (int i = 0; i < 4; ++i) {
        vec3 n = vec3(region.planes[i]);
        float nw = dot(n, w);
        if (dot(n, c) < -sqrt(b2 + (a2 - b2) * nw * nw)) return false;
    }
    float rz = sqrt(b2 + (a2 - b2) * w.z * w.z);
    // u = A⁻¹ e_z / R_z with A⁻¹ = b I + (a − b) w wᵀ; |u| = 1.
    vec3 u = (vec3(0.0f, 0.0f, b) + (a - b) * w.z * w) / rz;
    vec3 v = u - vec3(0.0f, 0.0f, 1.0f);
    float vv = dot(v, v);
    vec3 lo = vec3(1.0e30f), hi = vec3(-1.0e30f);
    for (int i = 0; i < 8; ++i) {
        vec3 p = vec3(region.corners[i]) - c;
        vec3 q = p / b + (1.0f / a - 1.0f / b) * dot(w, p) * w;     // A p
        if (vv > 1.0e-12f) q = q - v * (2.0f * dot(v, q) / vv);    // Q (A p)
        lo = min(lo, q);
        hi = max(hi, q);
    }
    // z' is exactly (p_z − c_z)/R_z: the slab's image, not only the corners' (equal up to rounding).
    lo.z = (-region.d1 - c.z) / rz;
    hi.z = (-region.d0 - c.z) / rz;
    vec3 gap = max(lo, vec3(0.0f)) + max(-hi, vec3(0.0f));
    return dot(gap, gap) <= 1.0f;
}
SLC_FN bool slcCullBoundInRegion(SlcCullBound cb, SlcRegion region) {
    return !slcCullBoundBoxesApart(cb, region.slopes, vec2(region.d0, region.d1)) && slcCullBoundMeetsRegion(cb, region);
}

// The coarse pass's test: can the bound reach the pyramid of the region's four side planes, at any depth?
// The tiles inside are tested exactly afterwards, so this only has to be conservative; it grows the bound
// once more by the tile tests' slack, so that rounding cannot make it stricter than a tile's test at the
// coarse tile's edge.
SLC_FN bool slcCullBoundInPyramid(SlcCullBound cb, SlcRegion region) {
    if (slcSlopeBoxesApart(cb.slopes, region.slopes)) return false;
    vec3 c = vec3(cb.centreA), w = vec3(cb.axisB);
    vec2 ab = slcGrownSemiAxes(cb.centreA.w, cb.axisB.w, cb.depths.z);
    for (int i = 0; i < 4; ++i) {
        vec3 n = vec3(region.planes[i]);
        float nw = dot(n, w);
        if (dot(n, c) < -sqrt(ab.y * ab.y + (ab.x * ab.x - ab.y * ab.y) * nw * nw)) return false;
    }
    return true;
}

#endif  // SLC_TILED_LAYOUT_GLSL
