// SLC shared header: constants, struct layouts, hashing, bound maths and the one VPL evaluation function.
//
// This file is valid GLSL 4.50 and valid C++17 at once: C++ includes it through <slc/shared.h>, which
// defines SLC_FN as `inline`, `precise` as nothing and brings glm's vector types and functions into scope.
// Every pass of every method and every CPU test uses these definitions, so they cannot drift apart.
// Rules that keep it valid in both languages: float literals carry `f`, no swizzles (vec3(v) instead of
// v.xyz), no out-parameters (return structs), no overloading on vector size.
//
// Notation follows docs/derivations.md: a VPL sits at x_v with normal n and unit ω_i towards the
// light, flux Φ; ω_o is the unit direction from the VPL to a receiver x at distance l; δ is the roulette
// threshold and ξ ∈ (0, 1] the VPL's random number; α = roughness², clamped to [SLC_ALPHA_MIN, 1].
#ifndef SLC_SHARED_GLSL
#define SLC_SHARED_GLSL

#ifndef SLC_FN
#define SLC_FN
#endif

const float SLC_PI = 3.14159265358979f;

// α_min: GGX α = roughness² is clamped to [SLC_ALPHA_MIN, 1]. Below it the spheroid becomes a needle of
// axis ratio a/b = (1+α²)/(2α) > 50, which is badly conditioned in float32 for the stretched-space tile
// tests, and 65,536 VPLs cannot resolve narrower lobes anyway. 0.01 still admits the paper's α = 0.02
// caustics. Above 1 the GGX D stops decreasing in θ_h and the spheroid bound would be wrong (docs/derivations.md §1.2).
const float SLC_ALPHA_MIN = 0.01f;

// Ranges are clamped to SLC_MAX_RANGE world units: unbiased as long as no receiver lies farther than that
// from a VPL (docs/derivations.md §1.4), and it keeps every squared extent (a² ≤ (r/α)² ≤ 1e28) finite in float32. With the
// receiver-aware roulette `tiled` shrinks bounds by down to 1/sqrt(SLC_RECEIVER_SCALE_MAX): there no
// receiver may lie farther than SLC_MAX_RANGE/4 (2.5e11 units).
const float SLC_MAX_RANGE = 1.0e12f;

// 1/l² is evaluated with l² ≥ SLC_MIN_DISTANCE2 (l ≥ 1e-4 world units) in every method, `reference`
// included, so a receiver on top of a VPL gives a large but finite value. The only other clamp of 1/l² is
// the host's optional, biased distance clamp (Settings::minDistance, SlcFrameUniforms::minDistance2).
const float SLC_MIN_DISTANCE2 = 1.0e-8f;

// One VPL's contribution to E is clamped per channel to SLC_MAX_CONTRIBUTION, so that absurd fluxes
// (Φ = 1e30) give finite sums over 2^16 VPLs instead of Inf. No real scene comes near it.
const float SLC_MAX_CONTRIBUTION = 1.0e30f;

// The diffuse VPL's tight sphere around its range lobe l_max = R·sqrt(cos θ_o) (docs/derivations.md §1.1, go-beyond (a)):
// centre x_v + 3^(-3/4)·R·n, radius sqrt(2)·3^(-3/4)·R, 0.239 times the volume of the sphere of radius R.
const float SLC_DIFFUSE_CENTER_OFFSET = 0.438691337650831f;
const float SLC_DIFFUSE_RADIUS_SCALE = 0.620403239401928f;

const uint SLC_KIND_DIFFUSE = 0u;
const uint SLC_KIND_GLOSSY = 1u;

// ---- bindings, units, light types and work-group sizes ----
// The module's C++ binds and dispatches with these, and its GLSL declares its blocks and local sizes with
// them: no binding, unit or group size is written as a literal anywhere else in the module.

// Storage blocks (std430).
const int SLC_BINDING_DIFFUSE_VPLS = 0;    // SlcPackedVpl[]: the diffuse VPLs, each class's live ones at its front
const int SLC_BINDING_CLASS_RANGES = 1;    // SlcClassRange[]: where each class's VPLs start, and how many live
const int SLC_BINDING_SLOT_SITES = 2;      // uint[]: RSM site of each VPL slot (the fixed shuffle)
const int SLC_BINDING_COUNTERS = 3;        // uint[]: per-pixel counters, only when asked for
const int SLC_BINDING_RAW_DIFFUSE_VPLS = 4; // SlcPackedVpl[]: generated diffuse VPLs before compaction (slot order)
const int SLC_BINDING_TILE_LISTS = 5;      // uint[]: tile lists (tiled), cluster entries (clustered)
const int SLC_BINDING_CLUSTER_COUNTS = 6;  // uint[]: VPLs per cluster (clustered)
const int SLC_BINDING_CLUSTER_OFFSETS = 7; // uint[clusters + 1]: exclusive prefix sum of the counts
const int SLC_BINDING_CLUSTER_LISTS = 8;   // uint[]: class-local VPL indices, cluster after cluster
const int SLC_BINDING_COARSE_MASKS = 9;    // uint[]: tiled's coarse-tile bitmasks (slcCoarseMaskOffset)
const int SLC_BINDING_TILE_DEPTHS = 10;    // uint[SLC_TILE_SLOT_WORDS per slot]: tiled's receiver extents (slcTileSlot)
const int SLC_BINDING_GLOSSY_VPLS = 11;    // SlcPackedVpl[]: the glossy VPLs, as SLC_BINDING_DIFFUSE_VPLS
const int SLC_BINDING_RAW_GLOSSY_VPLS = 12; // SlcPackedVpl[]: generated glossy VPLs, as SLC_BINDING_RAW_DIFFUSE_VPLS
const int SLC_BINDING_CULL_BOUNDS = 13;    // SlcCullBound[]: tiled's view-space bounds of one kind's VPLs (per frame)
const int SLC_BINDING_RANGE_WORDS = 14;    // uint[]: the range pass's live masks and offsets (slcRangeMaskWord)
// A VPL buffer larger than the driver's largest storage block is bound as windows of 2^vplWindowShift
// records (SlcFrameUniforms; programs built with SLC_VPL_WINDOWED, slc_buffers.glsl): window 0 at the
// buffer's binding above, window w ≥ 1 of buffer b (SLC_VPL_BUFFER_*) at SLC_VPL_WINDOW_BINDING(b, w). At most
// SLC_MAX_VPL_WINDOWS windows: the busiest windowed program then declares 2 × 4 VPL blocks and 5 others,
// within the 16 storage blocks per stage of llvmpipe and NVIDIA's drivers.
const int SLC_MAX_VPL_WINDOWS = 4;
const int SLC_VPL_BUFFER_DIFFUSE = 0;
const int SLC_VPL_BUFFER_GLOSSY = 1;
const int SLC_VPL_BUFFER_RAW_DIFFUSE = 2;
const int SLC_VPL_BUFFER_RAW_GLOSSY = 3;
const int SLC_VPL_BUFFERS = 4;
const int SLC_BINDING_VPL_WINDOWS = 15;    // SlcPackedVpl[]: windows 1 .. SLC_MAX_VPL_WINDOWS − 1 of each VPL buffer
const int SLC_STORAGE_BINDINGS = SLC_BINDING_VPL_WINDOWS + SLC_VPL_BUFFERS * (SLC_MAX_VPL_WINDOWS - 1);  // bindings 0 .. this − 1 (the state guard's)
// A macro, not a function: GLSL's layout(binding = ...) takes constant expressions only.
#define SLC_VPL_WINDOW_BINDING(buffer, window) (SLC_BINDING_VPL_WINDOWS + (buffer) * (SLC_MAX_VPL_WINDOWS - 1) + (window) - 1)
// Uniform blocks (std140).
const int SLC_BINDING_FRAME = 0;           // SlcFrameUniforms: everything constant over one frame
// Image units.
const int SLC_IMAGE_OUTPUT = 0;            // rgba32f irradiance E
const int SLC_IMAGE_SPECULAR = 1;          // rgba32f indirect specular radiance L_s (Settings::glossyReceivers)
const int SLC_IMAGES = SLC_IMAGE_SPECULAR + 1;  // image units 0 .. this − 1 (the state guard's)
// Texture units: the host's G-buffer (slcGbuffer0..3, slcDepth), the RSM, and one input of the pass.
const int SLC_UNIT_GBUFFER0 = 0;           // slcGbuffer0..3 at units 0..3
const int SLC_UNIT_DEPTH = 4;              // slcDepth
const int SLC_UNIT_RSM0 = 5;               // FrameInputs::rsm[0..3] at units 5..8
const int SLC_UNIT_PASS_INPUT = 9;         // the filter's input E, the raster methods' sub-image array
const int SLC_UNIT_SPECULAR_INPUT = 10;    // the same for L_s (Settings::glossyReceivers)
const int SLC_UNIT_DIFFUSE_VPLS = 11;      // the compacted VPL buffers as buffer textures (slc_buffers.glsl's
const int SLC_UNIT_GLOSSY_VPLS = 12;       //   texel reads, SLC_VPL_TEXELS)
const int SLC_UNIT_CULL_BOUNDS = 13;       // `tiled`'s view-space bounds as a buffer texture (its tests' reads)
const int SLC_UNITS = SLC_UNIT_CULL_BOUNDS + 1;  // units 0 .. this − 1 (the state guard's)

// Vertex attributes: the raster methods' proxy mesh (slc_proxy.vert): xyz = position, w = 0 on the proxy,
// 1 on the corners of its screen quad (see SLC_PROXY_MAX_NDC).
const int SLC_LOCATION_PROXY_POSITION = 0;

// Light types of FrameInputs::light (slc::LightType has the same values).
const int SLC_LIGHT_SPOT = 0;
const int SLC_LIGHT_DIRECTIONAL = 1;
const int SLC_LIGHT_POINT = 2;

// Work-group sizes (local_size in GLSL; the dispatch arithmetic in C++).
const int SLC_PIXEL_GROUP = 8;             // per-pixel passes: 8 × 8 invocations (slcZOrderInGroup)
const int SLC_GENERATE_GROUP = 64;         // VPL generation: one invocation per slot
const int SLC_RANGE_GROUP = 64;            // range pass: invocations (classes, slots) per group
const int SLC_CLUSTER_GROUP = 64;          // cluster count and fill: one invocation per cluster
const int SLC_SCAN_GROUP = 1024;           // cluster offsets: one group scans every count
// `tiled` (method_tiled.cpp) runs as passes without work-group barriers: tile extents (per pixel, atomics),
// coarse culling, culling (one invocation per tile), shading (per pixel). Each tile has SLC_TILE_SLOTS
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
// GL guarantees 65,535 work groups per dispatch dimension (the minimum of GL_MAX_COMPUTE_WORK_GROUP_COUNT,
// and llvmpipe's): a pass with one invocation per VPL slot (2^22 sites / 64 = 65,536 groups) spreads its
// groups over rows of at most this many (slc::detail::spreadGroups), invocation x of row r being index
// slcSpreadIndex(x, r, invocations per row).
const int SLC_MAX_GROUPS_PER_DIMENSION = 65535;
SLC_FN uint slcSpreadIndex(uint x, uint row, uint rowInvocations) { return x + row * rowInvocations; }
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

// Per-pixel counters (only with Settings::counters): SLC_COUNTERS_PER_PIXEL uints at pixel·stride, in this
// order: glossy positives, glossy true positives, diffuse positives, diffuse true positives, geometry (0/1),
// glossy evaluations, diffuse evaluations. Positives: VPLs in the pixel's list (tile, cluster, fragment);
// evaluations: those whose I(ω_o) was computed (they passed the per-pixel bound and half-space tests);
// true positives: those that passed the roulette. true positives ≤ evaluations ≤ positives.
const uint SLC_COUNTERS_PER_PIXEL = 7u;
const uint SLC_COUNTER_GEOMETRY = 4u;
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

// Where one interleave class's VPLs live: slots [first, first + slots) of each kind's section; after the
// range pass the live ones are compacted to [first, first + live).
struct SlcClassRange {
    uint first;
    uint slots;
    uint liveDiffuse;
    uint liveGlossy;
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
    float filterNormalPower;  // filter: exponent of n·n'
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
    uint padding1;
};

// Where the coarse mask of (class k, coarse tile c, kind) starts in the coarse-mask buffer: bit i of it is
// the class's i-th VPL of that kind (that kind's VPL first + i).
SLC_FN uint slcCoarseMaskOffset(uint k, uint coarse, uint coarseTiles, uint kind, uint maskWords) {
    return ((k * coarseTiles + coarse) * 2u + kind) * maskWords;
}
// Where the view-space bound of class k's VPL i (class-local) sits in tiled's bound buffer, which holds one
// window of VPL words [windowFirst, windowFirst + windowWords) of every class.
SLC_FN uint slcWindowBoundIndex(uint k, uint i, uint windowFirst, uint windowWords) {
    return k * windowWords * 32u + (i - windowFirst * 32u);
}
// After every mask, their summaries: bit j of summary word i set when mask word 32·i + j has any bit.
SLC_FN uint slcCoarseSummaryOffset(uint k, uint coarse, uint coarseTiles, uint kind, uint maskWords, uint classes) {
    return classes * coarseTiles * 2u * maskWords + slcCoarseMaskOffset(k, coarse, coarseTiles, kind, (maskWords + 31u) / 32u);
}

// The range pass's words (VplBuffers' range words): for class k, kind and word w of its slots, the mask of
// live slots (bit j: slot 32·w + j), then after all masks the number of live slots before the word.
SLC_FN uint slcRangeMaskWord(uint k, uint kind, uint word, uint classWords) { return (k * 2u + kind) * classWords + word; }
SLC_FN uint slcRangeOffsetWord(uint k, uint kind, uint word, uint classWords, uint classes) {
    return classes * 2u * classWords + slcRangeMaskWord(k, kind, word, classWords);
}

// Cross-bilateral filter of E: radius max(K, SLC_FILTER_MIN_RADIUS), so the footprint spans every class;
// the depth weight falls to 1/e at a relative depth step SLC_FILTER_DEPTH_SIGMA; the normal weight is
// (n·n')^SLC_FILTER_NORMAL_POWER. Tuned on `room` so that edges between walls stay sharp.
const int SLC_FILTER_MIN_RADIUS = 2;
const float SLC_FILTER_DEPTH_SIGMA = 0.02f;
const float SLC_FILTER_NORMAL_POWER = 16.0f;

// `clustered`: clusters are T × T sub-image pixels × SLC_CLUSTER_SLICES log depth slices.
const int SLC_CLUSTER_SLICES = 32;

// ---- interleaving and clusters ----
// The pixel class of a pixel: (x mod K) + K·(y mod K).
SLC_FN int slcPixelClass(ivec2 pixel, int interleave) {
    return pixel.x % interleave + interleave * (pixel.y % interleave);
}
// A cluster of `clustered`: (class k, tile of its sub-image, slice) in a class-major, then row-major order.
SLC_FN uint slcClusterId(int k, ivec2 tile, ivec2 tileGrid, int slice, int slices) {
    return ((uint(k) * uint(tileGrid.y) + uint(tile.y)) * uint(tileGrid.x) + uint(tile.x)) * uint(slices) + uint(slice);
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
SLC_FN uint slcVplId(uint site, uint kind) { return site * 2u + kind; }

SLC_FN float slcMax3(vec3 v) { return max(v.x, max(v.y, v.z)); }
SLC_FN float slcPow5(float x) { float x2 = x * x; return x2 * x2 * x; }
SLC_FN float slcClampAlpha(float roughness) { return clamp(roughness * roughness, SLC_ALPHA_MIN, 1.0f); }

// ---- GGX (docs/derivations.md §1.2, §1.4) ----
// D from the half vector's cos and sin², in the cancellation-free form α² / (π (sin² + α² cos²)²); the
// bracket is a convex combination of 1 and α², so it never falls below α².
SLC_FN float slcGgxD(float alpha, float cosH, float sin2H) {
    float a2 = alpha * alpha;
    float t = sin2H + a2 * cosH * cosH;
    return a2 / (SLC_PI * t * t);
}
// Smith Λ for GGX: (−1 + sqrt(1 + α² tan²θ)) / 2, written without tan: (s/|cos| − 1) / 2.
SLC_FN float slcSmithLambda(float alpha, float cosTheta) {
    float c = max(abs(cosTheta), 1.0e-30f);
    float s = sqrt(alpha * alpha + (1.0f - alpha * alpha) * c * c);
    return 0.5f * (s / c - 1.0f);
}
// G1^dist(ω)/|cos θ| = 2 / (|cos θ| + sqrt(α² + (1−α²) cos²θ)): no division by cos θ, → 2/α at grazing.
SLC_FN float slcG1DistOverCos(float alpha, float cosTheta) {
    float c = abs(cosTheta);
    return 2.0f / (c + sqrt(alpha * alpha + (1.0f - alpha * alpha) * c * c));
}
SLC_FN vec3 slcSchlick(vec3 f0, float cosD) {
    return f0 + (vec3(1.0f) - f0) * slcPow5(1.0f - clamp(cosD, 0.0f, 1.0f));
}
// F_max(ω_i): Schlick at the smallest ω_h·ω_i an upper-hemisphere ω_o allows, cos(π/4 + θ_i/2), written
// with half-angle identities (no acos).
SLC_FN vec3 slcFresnelMax(vec3 f0, float cosI) {
    float c = clamp(cosI, 0.0f, 1.0f);
    float minCosD = (sqrt(0.5f * (1.0f + c)) - sqrt(0.5f * (1.0f - c))) * 0.707106781186548f;
    return slcSchlick(f0, minCosD);
}

// Radiant intensity of a glossy VPL towards ω_o: Φ·f_GGX(ω_i, ω_o)·cos θ_o with Schlick F and
// height-correlated Smith G2, in the form f·cos θ_o = F·D·z_o / (2 (s_i z_o + s_o z_i)).
SLC_FN vec3 slcGlossyIntensity(vec3 n, vec3 wi, vec3 wo, float alpha, vec3 f0, vec3 flux) {
    float zo = dot(n, wo);
    float zi = dot(n, wi);
    if (zo <= 0.0f || zi <= 0.0f) return vec3(0.0f);
    vec3 h = normalize(wi + wo);  // |ω_i + ω_o| > 0: both have positive z
    float cosH = dot(n, h);
    vec3 nxh = cross(n, h);
    float d = slcGgxD(alpha, cosH, dot(nxh, nxh));
    float a2 = alpha * alpha;
    float si = sqrt(a2 + (1.0f - a2) * zi * zi);
    float so = sqrt(a2 + (1.0f - a2) * zo * zo);
    float fcos = d * zo / max(2.0f * (si * zo + so * zi), 1.0e-30f);
    return flux * slcSchlick(f0, dot(wi, h)) * fcos;
}
SLC_FN vec3 slcDiffuseIntensity(vec3 n, vec3 wo, vec3 albedo, vec3 flux) {
    return flux * albedo * (max(dot(n, wo), 0.0f) / SLC_PI);
}
SLC_FN vec3 slcVplIntensity(SlcVpl v, vec3 wo) {
    vec3 n = vec3(v.normalSite);
    if (uint(v.positionKind.w) == SLC_KIND_GLOSSY)
        return slcGlossyIntensity(n, vec3(v.wiXi), wo, v.albedoAlpha.w, vec3(v.f0), vec3(v.fluxRange));
    return slcDiffuseIntensity(n, wo, vec3(v.albedoAlpha), vec3(v.fluxRange));
}

// ---- random ranges (docs/derivations.md §1.1–§1.4) ----
// Glossy: r = sqrt(max_c(Φ F_max)_c / (2π δ ξ (|cos θ_i| + sqrt(α² + (1−α²) cos²θ_i)))), so that
// l_max(ω_o) ≤ s(ω_o) = r·sqrt(π D(cos(θ/2))). Written as sqrt(peak)·inversesqrt(·) so no square overflows.
SLC_FN float slcGlossyRange(vec3 flux, vec3 f0, float cosI, float alpha, float delta, float xi) {
    float peak = slcMax3(flux * slcFresnelMax(f0, cosI));
    if (!(peak > 0.0f) || !(cosI > 0.0f)) return 0.0f;
    float c = cosI;
    float denominator = 2.0f * SLC_PI * delta * xi * (c + sqrt(alpha * alpha + (1.0f - alpha * alpha) * c * c));
    return min(sqrt(peak) * inversesqrt(denominator), SLC_MAX_RANGE);
}
// Diffuse: R = sqrt(max_c(Φ ρ)_c / (π δ ξ)), and l_max(ω_o) = R·sqrt(cos θ_o).
SLC_FN float slcDiffuseRange(vec3 flux, vec3 albedo, float delta, float xi) {
    float peak = slcMax3(flux * albedo);
    if (!(peak > 0.0f)) return 0.0f;
    return min(sqrt(peak) * inversesqrt(SLC_PI * delta * xi), SLC_MAX_RANGE);
}
// The exact range towards ω_o: l_max = sqrt(max_c I_c(ω_o) / (δ ξ)), for tests and counters.
SLC_FN float slcExactRange(SlcVpl v, vec3 wo, float delta) {
    return sqrt(slcMax3(slcVplIntensity(v, wo))) * inversesqrt(delta * v.wiXi.w);
}

// ---- bounding volumes ----
SLC_FN vec3 slcMirror(vec3 n, vec3 wi) { return normalize(2.0f * dot(wi, n) * n - wi); }

// The GGX spheroid (docs/derivations.md §1.3): prolate, axis ω_r, semi-axes a = r(1+α²)/(2α) along it and b = r across,
// centre x_v + c·ω_r with c = r(1−α²)/(2α); the VPL is a focus. Reaches r/α forward and r·α backward.
struct SlcSpheroid {
    vec3 center;
    vec3 axis;
    float a;
    float b;
};
SLC_FN SlcSpheroid slcGlossySpheroid(vec3 position, vec3 n, vec3 wi, float alpha, float r) {
    SlcSpheroid s;
    s.axis = slcMirror(n, wi);
    s.a = r * (1.0f + alpha * alpha) / (2.0f * alpha);
    s.b = r;
    s.center = position + s.axis * (r * (1.0f - alpha * alpha) / (2.0f * alpha));
    return s;
}

struct SlcSphere {
    vec3 center;
    float radius;
};
// Baseline "bounding sphere centred at the VPL": radius r/α.
SLC_FN SlcSphere slcGlossyCenteredSphere(vec3 position, float alpha, float r) {
    SlcSphere s;
    s.center = position;
    s.radius = r / alpha;
    return s;
}
// Baseline "tighter sphere enclosing the ellipsoid": the spheroid's centre, radius a.
SLC_FN SlcSphere slcGlossyTightSphere(SlcSpheroid e) {
    SlcSphere s;
    s.center = e.center;
    s.radius = e.a;
    return s;
}
SLC_FN SlcSphere slcDiffuseSphere(vec3 position, vec3 n, float bigR) {
    SlcSphere s;
    s.center = position + n * (SLC_DIFFUSE_CENTER_OFFSET * bigR);
    s.radius = SLC_DIFFUSE_RADIUS_SCALE * bigR;
    return s;
}

// Fills the bound of a VPL from its position, normal, ω_i, α and range.
SLC_FN SlcVpl slcWithBound(SlcVpl v) {
    vec3 x = vec3(v.positionKind);
    vec3 n = vec3(v.normalSite);
    float range = v.fluxRange.w;
    if (uint(v.positionKind.w) == SLC_KIND_GLOSSY) {
        SlcSpheroid e = slcGlossySpheroid(x, n, vec3(v.wiXi), v.albedoAlpha.w, range);
        v.centerExtent = vec4(e.center, e.a);
        v.axisB = vec4(e.axis, e.b);
    } else {
        SlcSphere s = slcDiffuseSphere(x, n, range);
        v.centerExtent = vec4(s.center, s.radius);
        v.axisB = vec4(n, 0.0f);
    }
    return v;
}

// Fills ξ, the range and the bound of a VPL whose position, normal, ω_i, Φ, ρ, F0, α and kind are set.
SLC_FN SlcVpl slcAssignRange(SlcVpl v, float delta, float xi) {
    vec3 n = vec3(v.normalSite);
    vec3 flux = vec3(v.fluxRange);
    v.wiXi.w = xi;
    float range = uint(v.positionKind.w) == SLC_KIND_GLOSSY
                      ? slcGlossyRange(flux, vec3(v.f0), dot(n, vec3(v.wiXi)), v.albedoAlpha.w, delta, xi)
                      : slcDiffuseRange(flux, vec3(v.albedoAlpha), delta, xi);
    v.fluxRange.w = range;
    v.f0.w = range > 0.0f ? 1.0f : 0.0f;
    return slcWithBound(v);
}

// ---- the stored record (SlcPackedVpl) ----
// Octahedral coordinates of a unit vector (|p.x| + |p.y| ≤ 1), kept as two float32, and back: the
// round trip moves a vector by ~1e-7 rad, and every pass decodes the same bits to the same vector.
SLC_FN vec2 slcOctEncode(vec3 n) {
    float s = max(abs(n.x) + abs(n.y) + abs(n.z), 1.0e-30f);
    vec2 p = vec2(n.x, n.y) / s;
    if (n.z >= 0.0f) return p;
    return vec2((1.0f - abs(p.y)) * (p.x >= 0.0f ? 1.0f : -1.0f), (1.0f - abs(p.x)) * (p.y >= 0.0f ? 1.0f : -1.0f));
}
SLC_FN vec3 slcOctDecode(vec2 p) {
    precise vec3 v = vec3(p.x, p.y, 1.0f - abs(p.x) - abs(p.y));
    precise float t = max(-v.z, 0.0f);
    v.x += v.x >= 0.0f ? -t : t;
    v.y += v.y >= 0.0f ? -t : t;
    return normalize(v);
}
SLC_FN vec3 slcBitsToVec3(uint x, uint y, uint z) { return vec3(uintBitsToFloat(x), uintBitsToFloat(y), uintBitsToFloat(z)); }

// The record of a VPL whose position, normal, ω_i, Φ, range, α and its kind's colour (ρ or F0) and site
// are set (the generator's raw VPLs: range 0); live sets SLC_VPL_LIVE.
SLC_FN SlcPackedVpl slcPackVpl(SlcVpl v, bool live) {
    uint kind = uint(v.positionKind.w);
    bool glossy = kind == SLC_KIND_GLOSSY;
    vec2 n = slcOctEncode(vec3(v.normalSite));
    vec2 wi = slcOctEncode(vec3(v.wiXi));
    vec3 colour = glossy ? vec3(v.f0) : vec3(v.albedoAlpha);
    SlcPackedVpl p;
    p.positionId = uvec4(floatBitsToUint(v.positionKind.x), floatBitsToUint(v.positionKind.y),
                         floatBitsToUint(v.positionKind.z), slcVplId(uint(v.normalSite.w), kind) | (live ? SLC_VPL_LIVE : 0u));
    p.directions = uvec4(floatBitsToUint(n.x), floatBitsToUint(n.y), floatBitsToUint(wi.x), floatBitsToUint(wi.y));
    p.fluxRange = uvec4(floatBitsToUint(v.fluxRange.x), floatBitsToUint(v.fluxRange.y), floatBitsToUint(v.fluxRange.z),
                        floatBitsToUint(v.fluxRange.w));
    p.alphaColor = uvec4(floatBitsToUint(glossy ? v.albedoAlpha.w : 1.0f), floatBitsToUint(colour.x),
                         floatBitsToUint(colour.y), floatBitsToUint(colour.z));
    return p;
}
SLC_FN bool slcPackedLive(SlcPackedVpl p) { return (p.positionId.w & SLC_VPL_LIVE) != 0u; }
SLC_FN uint slcPackedKind(SlcPackedVpl p) { return p.positionId.w & 1u; }
SLC_FN uint slcPackedSite(SlcPackedVpl p) { return (p.positionId.w & ~SLC_VPL_LIVE) >> 1u; }

// The VPL a record of the given kind stores (slcPackedKind(p) == kind), with ξ = slcVplXi(seed, id) and the
// bound of its decoded values. A pass that knows the kind at compile time passes it, so that the compiler
// keeps only that kind's code.
SLC_FN SlcVpl slcUnpackVplOfKind(SlcPackedVpl p, uint seed, uint kind) {
    uint id = (p.positionId.w & ~SLC_VPL_LIVE & ~1u) | kind;
    bool glossy = kind == SLC_KIND_GLOSSY;
    vec3 n = slcOctDecode(vec2(uintBitsToFloat(p.directions.x), uintBitsToFloat(p.directions.y)));
    vec3 wi = slcOctDecode(vec2(uintBitsToFloat(p.directions.z), uintBitsToFloat(p.directions.w)));
    vec3 colour = slcBitsToVec3(p.alphaColor.y, p.alphaColor.z, p.alphaColor.w);
    float live = slcPackedLive(p) ? 1.0f : 0.0f;
    SlcVpl v;
    v.positionKind = vec4(slcBitsToVec3(p.positionId.x, p.positionId.y, p.positionId.z), float(kind));
    v.normalSite = vec4(n, float(slcPackedSite(p)));
    v.wiXi = vec4(wi, slcVplXi(seed, id));
    v.fluxRange = vec4(slcBitsToVec3(p.fluxRange.x, p.fluxRange.y, p.fluxRange.z), uintBitsToFloat(p.fluxRange.w));
    v.albedoAlpha = glossy ? vec4(0.0f, 0.0f, 0.0f, uintBitsToFloat(p.alphaColor.x)) : vec4(colour, 1.0f);
    v.f0 = glossy ? vec4(colour, live) : vec4(0.0f, 0.0f, 0.0f, live);
    return slcWithBound(v);
}
SLC_FN SlcVpl slcUnpackVpl(SlcPackedVpl p, uint seed) { return slcUnpackVplOfKind(p, seed, slcPackedKind(p)); }

// The record with the range the range pass drew (every other word as the generator wrote it).
SLC_FN SlcPackedVpl slcPackedWithRange(SlcPackedVpl p, float range) {
    p.fluxRange.w = floatBitsToUint(range);
    return p;
}

// ---- bounds at a receiver ----
// Bounds are inflated by this relative margin before the tests, so that float rounding between a bound and
// the exact roulette test (l_max/s reaches 0.99995 in BoundsTest) can never drop a contributing VPL.
const float SLC_BOUND_MARGIN = 1.0e-3f;
const int SLC_BOUND_ELLIPSOID = 0;
const int SLC_BOUND_SPHERE = 1;
const int SLC_BOUND_TIGHT_SPHERE = 2;

// The bound a method tests for a VPL, by SLC_BOUND_* mode, before margin and slack: the glossy spheroid
// (ellipsoid), the sphere around it (tight sphere: its centre, radius a), the sphere at the VPL of radius
// r/α (sphere); a diffuse VPL's sphere in every mode. A sphere has b = a and the axis (0, 0, 1).
SLC_FN SlcSpheroid slcTestedBound(SlcVpl v, int bound) {
    bool glossy = uint(v.positionKind.w) == SLC_KIND_GLOSSY;
    bool centred = glossy && bound == SLC_BOUND_SPHERE, stretched = glossy && bound == SLC_BOUND_ELLIPSOID;
    SlcSpheroid e;
    e.center = centred ? vec3(v.positionKind) : vec3(v.centerExtent);
    e.a = centred ? v.fluxRange.w / v.albedoAlpha.w : v.centerExtent.w;
    e.b = stretched ? v.axisB.w : e.a;
    e.axis = stretched ? vec3(v.axisB) : vec3(0.0f, 0.0f, 1.0f);
    return e;
}

// Whether the point at d = x − x_v from the VPL lies in its bound (inflated by SLC_BOUND_MARGIN), by
// SLC_BOUND_* mode (diffuse VPLs: their sphere): the exact test `splat` uses where it draws a screen quad
// instead of the proxy, and the per-pixel test of slcEvaluateVpl. Computed from d, as slcEvaluateVpl computes
// it, and the centre's offset from the VPL, never from the stored world-space centre, whose absolute
// rounding (an ulp of |C|) the relative margin could not cover far from the origin.
SLC_FN bool slcInsideBoundAt(SlcVpl v, int bound, vec3 d) {
    float m = 1.0f + SLC_BOUND_MARGIN;
    float range = v.fluxRange.w;
    if (uint(v.positionKind.w) != SLC_KIND_GLOSSY) {
        vec3 q = d - vec3(v.normalSite) * (SLC_DIFFUSE_CENTER_OFFSET * range);
        return dot(q, q) <= v.centerExtent.w * v.centerExtent.w * m * m;
    }
    float alpha = v.albedoAlpha.w;
    if (bound == SLC_BOUND_SPHERE) {
        float radius = range / alpha;
        return dot(d, d) <= radius * radius * m * m;
    }
    vec3 axis = vec3(v.axisB);
    vec3 q = d - axis * (range * (1.0f - alpha * alpha) / (2.0f * alpha));
    if (bound == SLC_BOUND_TIGHT_SPHERE) return dot(q, q) <= v.centerExtent.w * v.centerExtent.w * m * m;
    float along = dot(q, axis) / v.centerExtent.w;
    vec3 across = (q - dot(q, axis) * axis) / v.axisB.w;
    return along * along + dot(across, across) <= m * m;
}

SLC_FN bool slcInsideBound(SlcVpl v, int bound, vec3 x) {
    precise vec3 d = x - vec3(v.positionKind);
    return slcInsideBoundAt(v, bound, d);
}

// ---- the one evaluation function of a VPL at a receiver ----
// Shaders that evaluate pass SLC_PIXEL_TESTS (Settings::pixelTests, a program permutation: a compile-time
// constant costs nothing when off, where a uniform branch measured 10 % on llvmpipe).
#ifndef SLC_PIXEL_TESTS
#define SLC_PIXEL_TESTS 0
#endif
// Every method calls this, with the same inputs, so every method makes the same roulette decision for the
// same pixel and VPL (`precise` forbids the compiler from contracting the decisive arithmetic differently
// in different shaders).
//   roulette = false (`reference`): E += I(ω_o)/l² · cos θ_x, exactly.
//   roulette = true: p = min(1, max_c I_c / (δ l²)); evaluated iff ξ·δ·l² < max_c I_c (no division), and
//   then E += (I/l²)/p · cos θ_x, i.e. I/l² where p = 1 and I·δ/max_c I_c beyond.
//   With pixelTests (Settings::pixelTests), roulette mode first tests the receiver against the VPL's own
//   bound (the spheroid or the diffuse sphere, with SLC_BOUND_MARGIN, whatever bound the method culled
//   tiles with) and its tangent half-space: a receiver outside either fails the roulette test anyway
//   (l ≥ l_max(ω_o), or I(ω_o) = 0), so skipping it changes no image, only the work.
struct SlcEvaluation {
    vec3 irradiance;
    bool evaluated;  // I(ω_o) was computed: the receiver passed the bound and half-space tests
    bool passed;     // passed the exact roulette test (the VPL is a true positive for this receiver)
    vec3 incident;   // when passed: (I/l²)/p, the weighted irradiance at normal incidence (E = it · cos θ_x)
    vec3 towardsVpl; // when passed: −ω_o, unit, from the receiver to the VPL
};

// ---- the receiver-aware roulette (Settings::receiverRoulette, with glossy receivers; derivation in
// modules/slc/GLOSSY_RECEIVERS.md) ----
// A receiver raises its own probability: p(x, v) = min(1, max_c I_c · s / (δ l²)) with s = s(x, v) ∈ [1, U(x)],
// s = π·max_c f_s(x; −ω_o, ω_v)·cos θ_x: the receiver's GGX lobe towards this VPL against Lambert's 1/π (the
// roulette's I/l² already leaves out cos θ_x and ρ/π ≤ 1/π). s depends on the receiver and the VPL, never
// on ξ, so the estimator stays unbiased for E and L_s; s = 1 is the constant-δ roulette.
//   U(x) ≤ S(x) = min(SLC_RECEIVER_SCALE_MAX, max(1, max_c F_max / (2 α² s_v))) bounds s over every ω_o: with
// ω_v fixed, f_s·cos θ_x = F·D·z_x / (2 (s_v z_x + s_x z_v)) ≤ F·D / (2 s_v) ≤ F_max / (2π α² s_v), where
// s_v = sqrt(α² + (1 − α²) z_v²) and F_max = slcFresnelMax(F0, z_v). 1/S(x) is the issue's g(x), and
// SLC_RECEIVER_SCALE_MAX = 1/g_min keeps bounds finite: ranges scale as 1/√δ and every bound is homogeneous
// in r about the VPL, so a VPL whose receivers have S ≤ S_k is culled by its bound for δ/S_k, √S_k times
// the constant-δ bound (the fill grows with S_k, hence the floor).
const float SLC_RECEIVER_SCALE_MAX = 16.0f;
SLC_FN float slcReceiverScaleBound(vec3 nx, vec3 towardsViewer, float alpha, vec3 f0) {
    float zv = dot(nx, towardsViewer);
    if (!(zv > 0.0f)) return 1.0f;  // seen from behind: no specular lobe towards the viewer
    float a2 = alpha * alpha;
    float sv = sqrt(a2 + (1.0f - a2) * zv * zv);
    return clamp(slcMax3(slcFresnelMax(f0, zv)) / (2.0f * a2 * sv), 1.0f, SLC_RECEIVER_SCALE_MAX);
}
// What the evaluation knows of a receiver's lobe: its view direction, α and F0, U(x) = min(S(x), S_k) (the
// largest s it may use) and S_k (the scale its class's ranges were built with). slcConstantReceiver (both
// 1) is the constant-δ roulette, bit for bit.
struct SlcReceiver {
    vec3 towardsViewer;  // ω_v, unit
    float alpha;
    vec3 f0;
    float maxScale;      // U(x) ∈ [1, rangeScale]
    float rangeScale;    // S_k
};
SLC_FN SlcReceiver slcConstantReceiver() {
    SlcReceiver r;
    r.towardsViewer = vec3(0.0f, 0.0f, 1.0f);
    r.alpha = 1.0f;
    r.f0 = vec3(0.0f);
    r.maxScale = 1.0f;
    r.rangeScale = 1.0f;
    return r;
}
// s(x, v) for the VPL in direction towardsVpl: slcGlossyIntensity(n_x, ω_v, −ω_o, …, 1) = f_s·cos θ_x.
SLC_FN float slcReceiverScale(vec3 nx, SlcReceiver r, vec3 towardsVpl) {
    float lobe = SLC_PI * slcMax3(slcGlossyIntensity(nx, r.towardsViewer, towardsVpl, r.alpha, r.f0, vec3(1.0f)));
    return clamp(lobe, 1.0f, r.maxScale);
}

// The half-space pre-test rejects only when dot(n, d) < −SLC_HALFSPACE_TOLERANCE·|d|₁: four float ulps of the
// dot product's terms, so that the evaluation's own cos θ_o = dot(n, ω_o) would surely not be positive.
const float SLC_HALFSPACE_TOLERANCE = 4.0f / 16777216.0f;
// With the receiver-aware roulette, p = min(1, max_c I_c · s / (δ l²)) (s above; 1 for slcConstantReceiver),
// and the bound test is against the stored bound (built for δ/S_k) shrunk about the VPL by √(U/S_k): a
// receiver that passes has ξ δ l² < max_c I_c · U, so d·√(S_k/U) lies in the bound for δ/S_k.
// minDistance2 (≥ SLC_MIN_DISTANCE2) floors l² in 1/l² and in the roulette's threshold, never in ω_o: a
// floor above SLC_MIN_DISTANCE2 is the biased distance clamp (Settings::minDistance). It only lowers p, so
// every receiver that passes still lies in the VPL's range and bound: culling stays exact.
SLC_FN SlcEvaluation slcEvaluateVplFor(SlcVpl v, vec3 x, vec3 nx, float delta, bool roulette, bool pixelTests,
                                       SlcReceiver receiver, float minDistance2) {
    SlcEvaluation result;
    result.irradiance = vec3(0.0f);
    result.evaluated = false;
    result.passed = false;
    result.incident = vec3(0.0f);
    result.towardsVpl = vec3(0.0f);
    precise vec3 d = x - vec3(v.positionKind);
    bool receiverAware = roulette && receiver.maxScale > 1.0f;
    if (roulette && pixelTests) {
        precise float side = dot(vec3(v.normalSite), d);
        precise float size = abs(d.x) + abs(d.y) + abs(d.z);
        if (side < -SLC_HALFSPACE_TOLERANCE * size) return result;
        precise vec3 q = receiver.maxScale < receiver.rangeScale ? d * sqrt(receiver.rangeScale / receiver.maxScale) : d;
        if (!slcInsideBoundAt(v, SLC_BOUND_ELLIPSOID, q)) return result;
    }
    result.evaluated = true;
    precise float distance2 = max(dot(d, d), SLC_MIN_DISTANCE2);
    precise vec3 wo = d * inversesqrt(distance2);
    precise float l2 = max(distance2, minDistance2);
    precise vec3 intensity = slcVplIntensity(v, wo);
    precise float peak = slcMax3(intensity);
    if (!(peak > 0.0f)) return result;
    precise float threshold = delta * l2;
    precise float reach = receiverAware ? peak * slcReceiverScale(nx, receiver, -wo) : peak;
    if (roulette) {
        result.passed = v.wiXi.w * threshold < reach;
        if (!result.passed) return result;
    } else {
        result.passed = true;
    }
    precise float cosX = max(-dot(nx, wo), 0.0f);
    precise vec3 weighted = (!roulette || reach >= threshold) ? intensity / l2 : intensity * (delta / reach);
    result.irradiance = min(weighted * cosX, vec3(SLC_MAX_CONTRIBUTION));
    result.incident = weighted;
    result.towardsVpl = -wo;
    return result;
}
SLC_FN SlcEvaluation slcEvaluateVpl(SlcVpl v, vec3 x, vec3 nx, float delta, bool roulette, bool pixelTests) {
    return slcEvaluateVplFor(v, x, nx, delta, roulette, pixelTests, slcConstantReceiver(), SLC_MIN_DISTANCE2);
}

// ---- glossy receivers (Settings::glossyReceivers) ----
// A receiver's specular lobe is the same GGX as a glossy VPL's: α = roughness² clamped (slcClampAlpha) and
// F0 from the glTF material (slcF0, as the generator makes a VPL's). Its indirect radiance towards the
// viewer: L_s(x, ω_v) = Σ f_s(x; −ω_o, ω_v) · (I/l²)/p · cos θ_x over the VPLs that pass the roulette, with
// the same decision and the same weight 1/p as E: the decision does not depend on the receiver, so L_s is
// unbiased for any receiver BRDF. slcGlossyIntensity is reciprocal in its two directions (Schlick F at the
// half vector, GGX D, height-correlated G2) and puts the cosine on its third argument, so with ω_v second
// and −ω_o third it returns f_s · cos θ_x times its last argument: the cosine once.
SLC_FN vec3 slcF0(vec3 baseColor, float metallic, float specular) {
    return mix(vec3(min(0.04f * specular, 1.0f)), baseColor, metallic);
}
SLC_FN vec3 slcReceiverSpecular(SlcEvaluation e, vec3 nx, vec3 towardsViewer, float alphaX, vec3 f0X) {
    if (!e.passed) return vec3(0.0f);
    precise vec3 specular = slcGlossyIntensity(nx, towardsViewer, e.towardsVpl, alphaX, f0X, e.incident);
    return min(specular, vec3(SLC_MAX_CONTRIBUTION));
}

// The absolute rounding of taking a world point near c into view space (and of the receivers near it):
// a few ulps of the coordinates and of the view's translation (2^-20 = 16 float ulps of their sums). The
// relative SLC_BOUND_MARGIN cannot cover it far from the origin: at 10^4 units an ulp is ~1e-3, more than
// the margin of a 0.1-unit bound. Raster proxies, their depth tests and the tile tests add it.
SLC_FN float slcViewRoundingSlack(vec3 c, mat4 view) {
    vec3 t = vec3(view[3]);
    return (abs(c.x) + abs(c.y) + abs(c.z) + abs(t.x) + abs(t.y) + abs(t.z)) * (1.0f / 1048576.0f);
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

// The region of the view-space frustum through the NDC rectangle [ndcMin, ndcMax] between depths d0 ≤ d1.
SLC_FN SlcRegion slcMakeRegion(mat4 inverseProj, vec2 ndcMin, vec2 ndcMax, float d0, float d1) {
    vec3 rays[4];
    for (int i = 0; i < 4; ++i) {
        vec2 ndc = vec2((i == 1 || i == 2) ? ndcMax.x : ndcMin.x, (i >= 2) ? ndcMax.y : ndcMin.y);
        vec4 p = inverseProj * vec4(ndc.x, ndc.y, -1.0f, 1.0f);
        vec3 q = vec3(p) / p.w;
        rays[i] = q / (-q.z);  // the ray's point at depth 1
    }
    return slcMakeRegionFromRays(rays, d0, d1);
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

// Float bits whose unsigned order is the floats' order (for atomicMin / atomicMax on signed values).
SLC_FN uint slcOrderedBits(float f) {
    uint b = floatBitsToUint(f);
    return (b & 0x80000000u) != 0u ? ~b : (b | 0x80000000u);
}
SLC_FN float slcFromOrderedBits(uint b) { return uintBitsToFloat((b & 0x80000000u) != 0u ? (b & 0x7fffffffu) : ~b); }

// A bound grown to hold every point within `slack` of it (the rounding of taking points into view space):
// the spheroid (semi-axes a along its axis, b ≤ a across) scaled about its centre by 1 + slack/b, whose
// support h(ν) ≥ b grows by slack·h/b ≥ slack in every direction. Adding slack to each semi-axis would not
// do: across a needle's axis at an angle its support grows by only 2·sqrt(ab)/(a + b)·slack (0.28·slack at
// a = 50b, α = 0.01). Returns (a', b'); a sphere (a = b) grows by slack and stays a sphere.
SLC_FN vec2 slcGrownSemiAxes(float a, float b, float slack) {
    if (!(a > b && b > 0.0f)) return vec2(max(a, b) + slack);
    return vec2(a + a * (slack / b), b + slack);
}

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

// The tests for one VPL, as the CPU tests call them (the passes make the SlcCullBound once per frame).
SLC_FN bool slcVplInRegion(SlcVpl v, mat4 view, int bound, SlcRegion region) {
    return slcCullBoundInRegion(slcMakeCullBound(v, view, bound), region);
}
SLC_FN bool slcVplInPyramid(SlcVpl v, mat4 view, int bound, SlcRegion region) {
    return slcCullBoundInPyramid(slcMakeCullBound(v, view, bound), region);
}

// The raster methods' proxy vertex: a vertex p of the proxy mesh (which encloses the unit sphere) mapped
// onto the VPL's bound by the bound's affine map, inflated by SLC_BOUND_MARGIN. A spheroid is the affine
// image C + A⁻¹·p of the unit sphere, and an affine map keeps "the mesh encloses the sphere" (docs/derivations.md §5.2).
// slack: the bound is grown by it (slcGrownSemiAxes; slcViewRoundingSlack of the bound's centre).
SLC_FN vec3 slcProxyVertex(SlcVpl v, int bound, vec3 unitProxyVertex, float slack) {
    vec3 p = unitProxyVertex * (1.0f + SLC_BOUND_MARGIN);
    SlcSpheroid e = slcTestedBound(v, bound);
    if (uint(v.positionKind.w) != SLC_KIND_GLOSSY || bound != SLC_BOUND_ELLIPSOID) return e.center + (e.a + slack) * p;
    vec2 ab = slcGrownSemiAxes(e.a, e.b, slack);
    return e.center + ab.y * p + (ab.x - ab.y) * dot(e.axis, p) * e.axis;
}

// Where a proxy would project past |NDC| = SLC_PROXY_MAX_NDC (or reach the eye plane), float clipping of
// its triangles loses whole pixels (1e8-unit vertices at a 1e-6° field of view): `splat` then draws a screen
// quad for that VPL and tests the receiver against the bound exactly; `clustered` rasterizes the whole
// cluster grid for that triangle and clips it exactly per tile.
const float SLC_PROXY_MAX_NDC = 256.0f;

// Whether the proxy of `v` (the bound's enclosing sphere scaled by proxyRadius, the mesh's circumradius)
// reaches clip coordinates past SLC_PROXY_MAX_NDC times its largest w under clip = classProj · view (per
// clip row the sphere spans row·c ± R·|row.xyz|). That ratio is what float clipping loses precision on: it
// grows with the projection's scale (1e8 at a 1e-6° field of view), not with a proxy merely crossing the
// eye plane, which the rasterizer clips exactly enough and which stays a proxy (a screen quad would make
// every pixel of the sub-image a fragment).
SLC_FN bool slcProxyNeedsScreenQuad(SlcVpl v, int bound, mat4 view, mat4 classProj, float proxyRadius) {
    SlcSpheroid e = slcTestedBound(v, bound);  // its enclosing sphere: centre, radius a
    vec4 c = view * vec4(e.center, 1.0f);
    float r = e.a * (1.0f + SLC_BOUND_MARGIN) * proxyRadius;
    vec4 rowX = vec4(classProj[0][0], classProj[1][0], classProj[2][0], classProj[3][0]);
    vec4 rowY = vec4(classProj[0][1], classProj[1][1], classProj[2][1], classProj[3][1]);
    vec4 rowW = vec4(classProj[0][3], classProj[1][3], classProj[2][3], classProj[3][3]);
    float wMax = abs(dot(rowW, c)) + r * length(vec3(rowW));
    float x = abs(dot(rowX, c)) + r * length(vec3(rowX));
    float y = abs(dot(rowY, c)) + r * length(vec3(rowY));
    return !(max(x, y) <= SLC_PROXY_MAX_NDC * wMax);  // NaN or Inf: the quad, which is always exact
}

// `clustered` depth slices: `slices` slices spaced logarithmically from view depth `nearDepth`, with
// scale = slices / log(far / near); depths outside clamp to the first or last slice.
SLC_FN int slcDepthSlice(float d, float nearDepth, float scale, int slices) {
    return clamp(int(floor(log(max(d, nearDepth) / nearDepth) * scale)), 0, slices - 1);
}

#endif  // SLC_SHARED_GLSL
