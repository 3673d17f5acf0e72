// `tiled`, shading (per pixel): a receiver walks its list (its sub-tile's, or its Modified HalfZ half's
// with SLC_HALFZ_LISTS, of its class's list owner: its glossy group's for glossy VPLs) of one kind and one
// window in ascending VPL order and adds each VPL through
// slcEvaluateVpl to the E it reads back, so over the windows and kinds the sum adds exactly the terms
// `nocull` adds, in the same order (culled terms are exact zeros there). E starts cleared to zero.
#include "common/slc_shared.glsl"
#include "slc/tiled/slc_tiled_layout.glsl"
#define SLC_USES_VPLS
#define SLC_USES_CLASS_RANGES
#define SLC_USES_COUNTERS
#define SLC_USES_TILE_LISTS
#define SLC_USES_TILE_EXTENTS
#include "slc/slc_buffers.glsl"
#include "slc/slc_surface.glsl"
#include "slc/slc_specular.glsl"
#include "slc/tiled/slc_tiled_slots.glsl"

#ifndef SLC_HALFZ_LISTS
#define SLC_HALFZ_LISTS 0
#endif
#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif
#ifndef SLC_TILE_SUPERS
#define SLC_TILE_SUPERS 0
#endif
const int LISTS = SLC_HALFZ_LISTS != 0 ? SLC_TILE_LISTS_HALFZ : SLC_TILE_LISTS_SUB;

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;  // over a class's sub-image
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform image2D outIrradiance;

// The kind, a constant: each kind's program keeps only its own decoding and evaluation.
#ifndef SLC_SHADE_KIND
#define SLC_SHADE_KIND 0
#endif
const uint kind = uint(SLC_SHADE_KIND);
uniform uint windowFirst;   // first word of the owner's VPL bits in this window
uniform uint windowWords;   // words per list in this window

void main() {
    // Dispatched over the classes' sub-images (z = class), so that a group's pixels share a tile and lists,
    // in Z order, so that a SIMD block's lanes (consecutive invocations) share a sub-tile's list.
    int k = int(gl_GlobalInvocationID.z);
    ivec2 local = ivec2(gl_WorkGroupID.xy) * SLC_PIXEL_GROUP + slcZOrderInGroup(gl_LocalInvocationIndex);
    ivec2 pixel = local * slcFrame.interleave + ivec2(k % slcFrame.interleave, k / slcFrame.interleave);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    SlcSurface surface = slcDecodeSurface(pixel);
    if (!surface.valid) return;
    SlcTilePixel t = slcTilePixel(pixel, slcFrame.interleave, slcFrame.tile, slcFrame.tileGrid);
    int tiles = slcFrame.tileGrid.x * slcFrame.tileGrid.y;
    int list = t.subTile, owner = slcListOwner(kind, t.k, slcFrame.interleave, slcFrame.glossyInterleave);
    uint owners = uint(slcListOwners(kind, slcFrame.interleave, slcFrame.glossyInterleave));
    // With halves, the pixel's own class's split depth picks the half: the owner's near list holds every
    // member's near receivers.
#if SLC_HALFZ_LISTS
    float depth = -(slcFrame.view * vec4(surface.position, 1.0)).z;
    SlcExtent whole = slcTileExtent(t.k, t.tile, tiles);
    float halfZ = 0.5 * (whole.d0 + whole.d1);
    list = depth < halfZ ? 0 : 1;
#endif
    SlcClassRange range = classRanges[t.k];
    uint base = range.first[kind];
    vec3 sum = imageLoad(outIrradiance, pixel).rgb, specular = slcLoadSpecular(pixel);
    SlcReceiverLobe lobe = slcReceiverLobe(surface, range);
    uint positives = 0u, evaluated = 0u, passed = 0u;
    // The list's words in ascending order through its summaries (all of them, or those the summaries'
    // summaries mark).
#if SLC_TILE_SUPERS
    for (uint j = 0u; j < slcTileSuperWords(windowWords); ++j) {
        uint summaries = tileLists[slcTileSuperWord(owner, t.tile, tiles, list, LISTS, j, windowWords, owners)];
        while (summaries != 0u) {
            uint i = j * 32u + uint(findLSB(summaries));
            summaries &= summaries - 1u;
#else
    {
        for (uint i = 0u; i < slcTileSummaryWords(windowWords); ++i) {
#endif
            uint summary = tileLists[slcTileSummaryWord(owner, t.tile, tiles, list, LISTS, i, windowWords, owners)];
            // The summary's words in runs as long as the ray queue has room for another word's VPLs; the
            // run's rays after it (without visibility, one run).
            while (summary != 0u) {
                do {
                    uint w = i * 32u + uint(findLSB(summary));
                    summary &= summary - 1u;
                    uint bits = tileLists[slcTileListWord(owner, t.tile, tiles, list, LISTS, w, windowWords)];
                    while (bits != 0u) {
                        int bit = findLSB(bits);
                        bits &= bits - 1u;
                        SlcVpl v = slcLoadVpl(kind, base + (windowFirst + w) * 32u + uint(bit));
                        SlcEvaluation e = slcEvaluateBeforeRay(v, surface, lobe, true, SLC_PIXEL_TESTS != 0, pixel);
                        vec3 s = slcSpecularOf(e, lobe);
                        positives += 1u;
                        evaluated += e.evaluated ? 1u : 0u;
                        passed += e.passed ? 1u : 0u;
                        if (slcQueueRay(v, e, s)) continue;
                        sum += e.irradiance;
                        specular += s;
                    }
                } while (summary != 0u && slcRayQueueHasRoomFor(32u));
                slcTraceQueuedRays(surface, sum, specular);
            }
        }
    }
    imageStore(outIrradiance, pixel, vec4(sum, 1.0));
    slcStoreSpecular(pixel, specular);
#if SLC_COUNTERS
    uint index = uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL;
    counters[index + slcCounterSlot(kind, 0u)] += positives;
    counters[index + slcCounterSlot(kind, 1u)] += passed;
    counters[index + slcCounterSlot(kind, 2u)] += evaluated;
    counters[index + SLC_COUNTER_GEOMETRY] = 1u;
#if SLC_VISIBILITY
    counters[index + SLC_COUNTER_RAYS] += slcTracedRays;
    counters[index + SLC_COUNTER_BVH_NODES] += slcVisitedNodes;
#endif
#endif
}
