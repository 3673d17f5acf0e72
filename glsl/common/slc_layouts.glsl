// The layouts every method shares: per-pixel counters, the decoded and the stored VPL, the class ranges,
// the per-frame std140 block, the range pass's words, the filter's constants, interleaving and the
// hashes that key ξ on a VPL's id.
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_LAYOUTS_GLSL
#define SLC_LAYOUTS_GLSL

#include "common/slc_abi.glsl"

// Per-pixel counters (only with Settings::counters): SLC_COUNTERS_PER_PIXEL uints at pixel·stride, in this
// order: glossy positives, glossy true positives, diffuse positives, diffuse true positives, geometry (0/1),
// glossy evaluations, diffuse evaluations, shadow rays, BVH nodes visited. Positives: VPLs in the pixel's
// list (tile, cluster, fragment); evaluations: those whose I(ω_o) was computed (they passed the per-pixel
// bound and half-space tests); true positives: those that passed the roulette. true positives ≤
// evaluations ≤ positives. Rays (Settings::visibility; 0 without): the true positives whose contribution
// was non-zero, each traced; nodes: the BVH nodes their walks visited.
const uint SLC_COUNTERS_PER_PIXEL = 9u;
const uint SLC_COUNTER_GEOMETRY = 4u;
const uint SLC_COUNTER_RAYS = 7u;
const uint SLC_COUNTER_BVH_NODES = 8u;
// Slot of a kind's counter: what = 0 positives, 1 true positives, 2 evaluations.
SLC_FN uint slcCounterSlot(uint kind, uint what) {
    return what == 2u ? 5u + (kind == SLC_KIND_GLOSSY ? 0u : 1u) : (kind == SLC_KIND_GLOSSY ? 0u : 2u) + what;
}

// One VPL as the passes compute with it (decoded by slcUnpackVpl; never stored in this form):
//   positionKind  xyz = x_v (world)        w = kind (SLC_KIND_*)
//   normalSite    xyz = n (unit)           w = RSM site index (exact in float below 2^24)
//   wiXi          xyz = ω_i (unit)         w = ξ ∈ (0, 1]
//   fluxRange     xyz = Φ (class-scaled)   w = r (glossy) or R (diffuse), 0 when the VPL is dropped
//   albedoAlpha   xyz = ρ (diffuse; 0 for glossy)  w = α (clamped; 1 for diffuse)
//   f0            xyz = F0 (glossy; 0 for diffuse)  w = 1 when live, 0 when dropped (zero flux)
//   centerExtent  xyz = bound centre       w = a (glossy spheroid) or sphere radius (diffuse)
//   axisB         xyz = ω_r (unit)         w = b (glossy) or 0
struct SlcVpl {
    vec4 positionKind;
    vec4 normalSite;
    vec4 wiXi;
    vec4 fluxRange;
    vec4 albedoAlpha;
    vec4 f0;
    vec4 centerExtent;
    vec4 axisB;
};

// One VPL as the buffers store it, std430: 4 × uvec4 = 64 bytes; 2^20 sites of one kind = 64 MiB.
//   positionId   xyz = x_v (float bits)   w = slcVplId(site, kind), | SLC_VPL_LIVE while live
//   directions   xy = n, zw = ω_i: float32 octahedral coordinates (slcOctEncode)
//   fluxRange    xyz = Φ (float bits)     w = r or R (float bits; 0 until the range pass sets it)
//   alphaColor   x = α (glossy; 1 for diffuse)   yzw = F0 (glossy) or ρ (diffuse), float bits
// Only the unit vectors are encoded (to ~1e-7 rad); Φ keeps float32's range, so neither a 1e30 W light
// nor a tiny flux changes on the way. ξ is not stored: slcUnpackVpl draws it again from (seed, id), and
// derives the bound from the decoded values, so the range pass, every method and the CPU tests evaluate
// the same VPL and make the same roulette decisions.
// Read through a buffer texture (GL_RGBA32UI), a record is SLC_VPL_TEXELS_PER_RECORD texels, in this order.
const uint SLC_VPL_TEXELS_PER_RECORD = 4u;
struct SlcPackedVpl {
    uvec4 positionId;
    uvec4 directions;
    uvec4 fluxRange;
    uvec4 alphaColor;
};
const uint SLC_VPL_LIVE = 0x80000000u;

// Where one interleave class's VPLs of each kind live: slots [first, first + slots) of the kind's buffer;
// after the range pass the live ones are compacted to [first, first + live). A diffuse class's slots are its
// own; a glossy one's are its glossy group's (slcGlossyGroup), shared by the group's (K / K_g)² classes.
struct SlcClassRange {
    uint first[SLC_KIND_COUNT];
    uint slots[SLC_KIND_COUNT];
    uint live[SLC_KIND_COUNT];  // live VPLs of each kind (SLC_KIND_*) after the range pass
    // The receiver scale S_k (float bits) the class's random ranges were built with: 1.0 unless the
    // receiver-aware roulette raised it to the class's largest slcReceiverScaleBound (slc_receiver_scale.comp).
    uint rangeScaleBits;
};

// Everything the module's passes read that is constant over one frame: one std140 uniform block at
// SLC_BINDING_FRAME, written once per frame (Filament's PerViewUib). Only 16-byte-aligned members precede
// the vec2 pairs and scalars, so the C++ layout is the std140 one (static_asserted in <slc/shared.h>).
struct SlcFrameUniforms {
    mat4 view;                // world → view
    mat4 inverseProj;         // clip → view
    mat4 inverseViewProj;     // clip → world (slcReconstructPosition)
    vec4 lightPosition;       // xyz: spot and point lights
    vec4 lightDirection;      // xyz: unit, the way the light shines
    vec4 viewPosition;        // xyz: the camera in world space (from the view matrix), for L_s's ω_v
    ivec2 size;               // G-buffer and output size (slcSize)
    ivec2 siteGrid;           // RSM strata (slc::siteGrid)
    ivec2 tileGrid;           // tiles per class sub-image (tiled, clustered)
    vec2 clusterHalfCell;     // half a cluster-grid cell in NDC: 1 / tileGrid
    int interleave;           // K
    int tile;                 // T
    int lightType;            // SLC_LIGHT_*
    int clusterSlices;        // clustered: log depth slices
    float delta;              // δ
    float clusterSliceNear;   // clustered: view depth where slice 0 starts
    float clusterSliceScale;  // clustered: slices / log(far / near)
    float filterDepthSigma;   // filter: relative depth step where the weight falls to 1/e
    int filterRadius;         // filter: max(K, SLC_FILTER_MIN_RADIUS)
    uint seed;                // ξ = hash(seed, VPL id)
    uint vplSeed;             // sites' jitter
    uint siteCount;           // N
    uint classCount;          // K²
    uint glossyGenerated;     // 1 when glossy VPLs are generated (the glossy VPL buffers exist)
    uint shadeDiffuse;        // 1 when the frame shades diffuse VPLs
    uint shadeGlossy;         // 1 when it shades glossy VPLs
    int rsmWidth;             // FrameInputs::rsmSize: the rectangle of texels the sites stratify
    int rsmHeight;
    int coarseTile;           // tiled: tiles per coarse tile side; 0 = flat culling (no coarse pass)
    uint classWords;          // ⌈most class slots / 32⌉: words of one bit per slot of a class
    uint vplWindowShift;      // records per VPL window: 2^this (only programs built with SLC_VPL_WINDOWED read it)
    float minDistance2;       // l² floor of 1/l²: max(SLC_MIN_DISTANCE2, Settings::minDistance²)
    float visibilityThreshold;  // Visibility::Rays: τ, the shadow-ray roulette's threshold (slcShadowRayTraced)
    uint padding1;
    mat4 viewProj;            // world → clip: this frame's proj · view (temporal reprojection)
    mat4 previousViewProj;    // the same of the frame before (FrameInputs::previousViewProj)
    float historyCap;         // temporal: the most frames a history counts (Settings::historyCap)
    int temporalBlock;        // temporal: side of the gradient test's blocks, max(K, SLC_TEMPORAL_MIN_BLOCK)
    uint temporalStill;       // temporal: 1 when previousViewProj is viewProj (no reprojection)
    float temporalFilterFull; // temporal: frames the filter stays at full strength, max(1, K² · SLC_TEMPORAL_FILTER_FULL_SHARE)
    uint glossyPatch;         // 1: glossy VPLs take their patch's lobe (GlossyVpls::Patch)
    float patchFrames;        // the frames an accumulation's history holds so far (1 without): the patch shrinks by its √
    int glossyInterleave;     // K_g: glossy VPLs are interleaved K_g × K_g (a divisor of K)
    int glossyFilterRadius;   // filter of the glossy VPLs' part (split outputs): max(K_g, SLC_FILTER_MIN_RADIUS)
    float glossyTemporalFilterFull;  // temporalFilterFull of the glossy VPLs' part: max(1, K·K_g · SLC_TEMPORAL_FILTER_FULL_SHARE) (docs/temporal.md)
    uint splitKinds;          // 1: the passes write the glossy VPLs' part apart (SLC_IMAGE_GLOSSY_*), filtered at its own radius
    uint siteImportance;      // 1: sites warped through the RSM's importance CDF (SiteSampling::Importance)
    float visibilityEpsilon;  // visibility: the shadow ray's ε in world units (common/slc_visibility.glsl)
};

// The range pass's words (VplBuffers' range words): for class k, kind and word w of its slots, the mask of
// live slots (bit j: slot 32·w + j), then after all masks the number of live slots before the word.
SLC_FN uint slcRangeMaskWord(uint k, uint kind, uint word, uint classWords) { return (k * SLC_KIND_COUNT + kind) * classWords + word; }
SLC_FN uint slcRangeOffsetWord(uint k, uint kind, uint word, uint classWords, uint classes) {
    return classes * SLC_KIND_COUNT * classWords + slcRangeMaskWord(k, kind, word, classWords);
}

// Cross-bilateral filter of E: radius max(K, SLC_FILTER_MIN_RADIUS), so the footprint spans every class;
// the depth weight falls to 1/e at a relative depth step SLC_FILTER_DEPTH_SIGMA; the normal weight is
// (n·n')^16, 16 = 2^SLC_FILTER_NORMAL_SQUARINGS (the filter squares instead of calling pow). Tuned on `room`
// so that edges between walls stay sharp.
const int SLC_FILTER_MIN_RADIUS = 2;
const float SLC_FILTER_DEPTH_SIGMA = 0.02f;
// The plane weight (FilterEdge::Plane) falls to 1/e at SLC_FILTER_PLANE_SIGMA pixel footprints off the
// pixel's tangent plane.
const float SLC_FILTER_PLANE_SIGMA = 2.0f;
const int SLC_FILTER_NORMAL_SQUARINGS = 4;

// ---- temporal accumulation (docs/temporal.md) ----
// A history sample is the same receiver when its plane lies within SLC_TEMPORAL_PLANE_TOLERANCE pixel
// footprints of this frame's receiver and their normals agree to SLC_TEMPORAL_NORMAL_COS.
const float SLC_TEMPORAL_PLANE_TOLERANCE = 1.0f;
const float SLC_TEMPORAL_NORMAL_COS = 0.9f;
// The gradient test compares block means over blocks of max(K, SLC_TEMPORAL_MIN_BLOCK) pixels a side (a
// block of K × K holds every interleave class once) and, where they differ by more than
// SLC_TEMPORAL_GRADIENT_Z standard errors, cuts the block's history to the length whose bias matches the
// new frame's noise (slc_temporal_gradient.comp).
const int SLC_TEMPORAL_MIN_BLOCK = 4;
const float SLC_TEMPORAL_GRADIENT_Z = 1.25f;
// The filter of an accumulated output keeps its full strength until the history holds n_0 = K² ·
// SLC_TEMPORAL_FILTER_FULL_SHARE frames, then narrows as σ_n = σ_1 · (n / n_0)^(−SLC_TEMPORAL_FILTER_FALLOFF).
// Measured on `room` at 160 × 90, K = 8, the plane-weighted filter (docs/temporal.md): shares of 1/16 and
// 1/4 or falloffs of 0.4 and 0.6 leave more error at 16 or 64 frames.
const float SLC_TEMPORAL_FILTER_FULL_SHARE = 0.125f;
const float SLC_TEMPORAL_FILTER_FALLOFF = 0.5f;
// slcEncodeSurfaceRecord's w for a pixel without a surface (packSnorm2x16 never writes −32768).
const uint SLC_TEMPORAL_NO_SURFACE = 0x80008000u;

// ---- importance sampling of the sites (SiteSampling::Importance, slc/slc_site_importance.glsl) ----
// A texel's importance: what it reflects diffusely, plus what it reflects glossily times the lobe's peak
// 1/α², at most SLC_SITE_SHARPNESS_MAX (α = 0.25: sharper lobes than that are not sampled more still, which
// kept caustic's relMSE lowest, 1.50 against 1.80 at 64: docs/derivations.md §8). The pdf mixes in SLC_SITE_UNIFORM_SHARE of the
// uniform one, so that every texel keeps a floor (and every RSM row at least that share / H of the mass,
// far above the float rounding of the prefix sums the warp searches).
const float SLC_SITE_SHARPNESS_MAX = 16.0f;
const float SLC_SITE_UNIFORM_SHARE = 0.25f;

// ---- interleaving ----
// The pixel class of a pixel: (x mod K) + K·(y mod K).
SLC_FN int slcPixelClass(ivec2 pixel, int interleave) {
    return pixel.x % interleave + interleave * (pixel.y % interleave);
}
// Glossy VPLs are interleaved K_g × K_g, K_g a divisor of K: the glossy group of pixel class k = (kx, ky)
// is (kx mod K_g) + K_g·(ky mod K_g), the pixel's class at K_g, so the group's pixels are those of its
// (K / K_g)² member classes. Slots are laid out by position p = group · (K / K_g)² + member, so that a
// group's slots are its members' slots, one run; the member with kx < K_g and ky < K_g (member 0) is the
// group's canonical class, which its group-wide passes run for. K_g = K: every position is its class.
SLC_FN int slcGlossyGroup(int k, int interleave, int glossyInterleave) {
    return (k % interleave) % glossyInterleave + glossyInterleave * ((k / interleave) % glossyInterleave);
}
SLC_FN int slcGroupCanonicalClass(int g, int interleave, int glossyInterleave) {
    return g % glossyInterleave + interleave * (g / glossyInterleave);
}
SLC_FN int slcCanonicalClass(int k, int interleave, int glossyInterleave) {
    return slcGroupCanonicalClass(slcGlossyGroup(k, interleave, glossyInterleave), interleave, glossyInterleave);
}
// Member j (0 .. (K / K_g)² − 1) of the glossy group whose canonical class is c: c moved by K_g pixels per
// member step in x, then in y.
SLC_FN int slcGroupMember(int c, int j, int interleave, int glossyInterleave) {
    int m = interleave / glossyInterleave;
    return c + glossyInterleave * (j % m) + interleave * glossyInterleave * (j / m);
}
SLC_FN int slcClassAtPosition(int p, int interleave, int glossyInterleave) {
    int m = interleave / glossyInterleave, members = m * m;
    return slcGroupMember(slcGroupCanonicalClass(p / members, interleave, glossyInterleave), p % members, interleave,
                          glossyInterleave);
}

// ---- hashing: PCG output permutation; identical bits in C++ and GLSL ----
SLC_FN uint slcHash(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}
SLC_FN uint slcHash2(uint a, uint b) { return slcHash(a ^ slcHash(b + 0x9e3779b9u)); }
// [0, 1) with 24 bits, exact in float.
SLC_FN float slcUnitFloat(uint h) { return float(h >> 8u) * (1.0f / 16777216.0f); }
// The VPL's roulette number: ξ = 1 − u ∈ (0, 1], so the range r ∝ ξ^(-1/2) stays finite.
SLC_FN float slcVplXi(uint seed, uint vplId) { return 1.0f - slcUnitFloat(slcHash2(seed, vplId)); }
SLC_FN uint slcVplId(uint site, uint kind) { return site * SLC_KIND_COUNT + kind; }

#endif  // SLC_LAYOUTS_GLSL
