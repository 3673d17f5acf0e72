// SLC's ABI: the numbers every pass and the C++ side agree on: π, the numeric limits, the VPL kinds,
// storage bindings, image and texture units, attribute locations, light types, work-group sizes.
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_ABI_GLSL
#define SLC_ABI_GLSL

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
const uint SLC_KIND_DIFFUSE = 0u;
const uint SLC_KIND_GLOSSY = 1u;
// Loops over the kinds run SLC_KIND_DIFFUSE .. SLC_KIND_COUNT − 1 (the kind is a VPL id's low bit).
const uint SLC_KIND_COUNT = 2u;

// ---- bindings, units, light types and work-group sizes ----
// The module's C++ binds and dispatches with these, and its GLSL declares its blocks and local sizes with
// them: no binding, unit or group size is written as a literal anywhere else in the module.

// Storage blocks (std430).
const int SLC_BINDING_DIFFUSE_VPLS = 0;    // SlcPackedVpl[]: the diffuse VPLs, each class's live ones at its front
const int SLC_BINDING_CLASS_RANGES = 1;    // SlcClassRange[]: where each class's VPLs start, and how many live
const int SLC_BINDING_SLOT_SITES = 2;      // uint[]: RSM site of each VPL slot (the fixed shuffle)
const int SLC_BINDING_COUNTERS = 3;        // uint[]: per-pixel counters, only when asked for
const int SLC_BINDING_RAW_DIFFUSE_VPLS = 4; // SlcPackedVpl[]: generated diffuse VPLs before compaction (slot order)
// Bindings 5–10 and 13 hold the buffers of the frame's method (one method runs per frame, and the state guard
// gives every binding back): tiled's and clustered's below, or a new technique's, from SLC_BINDING_METHOD_OWN.
const int SLC_BINDING_METHOD_OWN = 5;
const int SLC_BINDING_TILE_LISTS = SLC_BINDING_METHOD_OWN;       // uint[]: tiled's tile lists (slcTileListWord)
const int SLC_BINDING_CLUSTER_ENTRIES = SLC_BINDING_METHOD_OWN;  // uint[]: clustered's (near, far) slices per
                                                                 //   (class, VPL, tile)
const int SLC_BINDING_CLUSTER_COUNTS = 6;  // uint[]: VPLs per cluster (clustered)
const int SLC_BINDING_CLUSTER_OFFSETS = 7; // uint[clusters + 1]: exclusive prefix sum of the counts
const int SLC_BINDING_CLUSTER_LISTS = 8;   // uint[]: class-local VPL indices, cluster after cluster
const int SLC_BINDING_COARSE_MASKS = 9;    // uint[]: tiled's coarse-tile bitmasks (slcCoarseMaskOffset)
const int SLC_BINDING_TILE_EXTENTS = 10;    // uint[SLC_TILE_SLOT_WORDS per slot]: tiled's receiver extents (slcTileSlot)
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
// The windows follow the fixed blocks above, whose bindings run 0 .. SLC_BINDING_RANGE_WORDS (shared.h checks
// that each is used once, the method's aliases excepted): a new fixed block is the next binding, and the
// windows, the state guard's range and the catalogue's block count follow.
const int SLC_BINDING_VPL_WINDOWS = SLC_BINDING_RANGE_WORDS + 1;  // SlcPackedVpl[]: windows 1 .. SLC_MAX_VPL_WINDOWS − 1 of each VPL buffer
const int SLC_STORAGE_BINDINGS = SLC_BINDING_VPL_WINDOWS + SLC_VPL_BUFFERS * (SLC_MAX_VPL_WINDOWS - 1);  // bindings 0 .. this − 1 (the state guard's)
// A macro, not a function: GLSL's layout(binding = ...) takes constant expressions only.
#define SLC_VPL_WINDOW_BINDING(buffer, window) (SLC_BINDING_VPL_WINDOWS + (buffer) * (SLC_MAX_VPL_WINDOWS - 1) + (window) - 1)
// Uniform blocks (std140).
const int SLC_BINDING_FRAME = 0;           // SlcFrameUniforms: everything constant over one frame
// Image units.
const int SLC_IMAGE_OUTPUT = 0;            // rgba32f irradiance E
const int SLC_IMAGE_SPECULAR = 1;          // rgba32f indirect specular radiance L_s (Settings::glossyReceivers)
const int SLC_IMAGE_OUTPUT_COUNT = SLC_IMAGE_SPECULAR + 1;  // one per slc::Output, in its order
// Temporal accumulation's passes (slc/temporal/), run once per accumulated output:
const int SLC_IMAGE_TEMPORAL_FRAME = 2;        // rgba32f the output being accumulated: this frame's, then the mean
const int SLC_IMAGE_TEMPORAL_HISTORY = 3;      // rgba32f the history this frame writes: rgb mean, a = frames n
const int SLC_IMAGE_TEMPORAL_SURFACE = 4;      // rgba32ui this frame's receivers (slcEncodeHistorySurface)
const int SLC_IMAGE_TEMPORAL_REPROJECTED = 5;  // rgba32f the last history at this frame's receivers: rgb, a = n
// With split kinds (SlcFrameUniforms::splitKinds), the glossy VPLs' part of E and of L_s, where a pass that
// shades both kinds at once writes it (the passes of one kind bind the parts at the outputs' own units), and
// where the filter's x pass writes the part it filtered.
const int SLC_IMAGE_GLOSSY_OUTPUT = 6;         // rgba32f the glossy VPLs' part of E
const int SLC_IMAGE_GLOSSY_SPECULAR = 7;       // rgba32f the glossy VPLs' part of L_s
const int SLC_IMAGES = SLC_IMAGE_GLOSSY_SPECULAR + 1;  // image units 0 .. this − 1 (the state guard's)
// Texture units: the host's G-buffer (slcGbuffer0..3, slcDepth), the RSM, and one input of the pass.
const int SLC_UNIT_GBUFFER0 = 0;           // slcGbuffer0..3 at units 0..3
const int SLC_UNIT_DEPTH = 4;              // slcDepth
const int SLC_UNIT_RSM0 = 5;               // FrameInputs::rsm[0..3] at units 5..8
const int SLC_UNIT_PASS_INPUT = 9;         // the filter's input E, the raster methods' sub-image array
const int SLC_UNIT_SPECULAR_INPUT = 10;    // the same for L_s (Settings::glossyReceivers)
const int SLC_UNIT_DIFFUSE_VPLS = 11;      // the compacted VPL buffers as buffer textures (slc_buffers.glsl's
const int SLC_UNIT_GLOSSY_VPLS = 12;       //   texel reads, SLC_VPL_TEXELS)
const int SLC_UNIT_CULL_BOUNDS = 13;       // `tiled`'s view-space bounds as a buffer texture (its tests' reads)
const int SLC_UNIT_TEMPORAL_HISTORY = 14;  // the last frame's history (reprojection); this frame's (the filter's n)
const int SLC_UNIT_TEMPORAL_SURFACE = 15;  // the last frame's receivers (usampler2D, slcDecodeHistorySurface)
// Split kinds: the filter's input of the glossy VPLs' part, and that part's history (the filter's n).
const int SLC_UNIT_GLOSSY_PART_INPUT = 16;
const int SLC_UNIT_GLOSSY_TEMPORAL_HISTORY = 17;
// The filter's guide: every pixel's surface decoded once per frame (slcEncodeSurfaceRecord).
const int SLC_UNIT_FILTER_GUIDE = 18;
// The RSM's importance CDF (SiteSampling::Importance, slc_site_cdf.comp), read by the generator.
const int SLC_UNIT_SITE_CDF = 19;
// Visibility (Settings::visibility): the BVH's nodes and triangles as buffer textures (common/slc_visibility.glsl).
const int SLC_UNIT_BVH_NODES = 20;
const int SLC_UNIT_BVH_TRIANGLES = 21;
// The host's occlusion hook's inputs (FrameInputs::occlusion, slc/slc_visibility.glsl): a buffer texture of
// the host's per-triangle data and a 2D array texture (e.g. its alpha masks).
const int SLC_UNIT_OCCLUSION_DATA = 22;
const int SLC_UNIT_OCCLUSION_TEXTURES = 23;
const int SLC_UNITS = SLC_UNIT_OCCLUSION_TEXTURES + 1;  // units 0 .. this − 1 (the state guard's)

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
// GL guarantees 65,535 work groups per dispatch dimension (the minimum of GL_MAX_COMPUTE_WORK_GROUP_COUNT,
// and llvmpipe's): a pass with one invocation per VPL slot (2^22 sites / 64 = 65,536 groups) spreads its
// groups over rows of at most this many (slc::detail::spreadGroups), invocation x of row r being index
// slcSpreadIndex(x, r, invocations per row).
const int SLC_MAX_GROUPS_PER_DIMENSION = 65535;
SLC_FN uint slcSpreadIndex(uint x, uint row, uint rowInvocations) { return x + row * rowInvocations; }

#endif  // SLC_ABI_GLSL
