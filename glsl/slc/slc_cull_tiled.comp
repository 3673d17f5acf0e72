// `tiled`: the paper's method. One work group per T×T tile of one interleave class's sub-image (pixels
// (K·i + s_x, K·j + s_y)), read and written in place: no split or merge passes.
//   1. each invocation decodes its pixel; the group reduces the view depth (background excluded) to
//      [minZ, maxZ], HalfZ = the midpoint, and Modified HalfZ's two ranges: [minZ, maxNear] for pixels
//      below HalfZ and [minFar, maxZ] for the rest;
//   2. the class's VPLs are culled in chunks of SLC_TILE_CHUNK against both halves' regions with the chosen bound
//      (SLC_BOUND: 0 ellipsoid, 1 sphere, 2 tight sphere); survivors set a bit in that half's list;
//   3. each pixel walks its half's list in ascending VPL order and shades through slcEvaluateVpl, so the
//      sum adds exactly the terms `nocull` adds, in the same order (culled terms are exact zeros there).
// Shared memory: 2 lists × SLC_TILE_CHUNK_WORDS words (2 × 128 × 4 B = 1 KiB) + a few words, far inside llvmpipe's
// 32 KiB, for any VPL count: a chunk's list cannot overflow, and any number of chunks is worked through.
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"
#include "slc/slc_surface.glsl"

#ifndef SLC_TILE
#define SLC_TILE 16
#endif
#ifndef SLC_BOUND
#define SLC_BOUND 0
#endif
#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif
#ifndef SLC_CAPTURE_LISTS
#define SLC_CAPTURE_LISTS 0
#endif
#define SLC_GROUP (SLC_TILE * SLC_TILE)

layout(local_size_x = SLC_TILE, local_size_y = SLC_TILE) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform writeonly image2D outIrradiance;

shared uint depthBits[4];          // minZ, maxZ, maxNear, minFar as float bits (depths are positive)
shared uint lists[2][SLC_TILE_CHUNK_WORDS];
shared SlcRegion regions[2];
shared bool halfUsed[2];

void main() {
    int interleave = slcFrame.interleave;
    mat4 view = slcFrame.view;
    int k = int(gl_WorkGroupID.z);
    ivec2 sub = ivec2(k % interleave, k / interleave);
    ivec2 local = ivec2(gl_LocalInvocationID.xy);
    uint lane = gl_LocalInvocationIndex;
    ivec2 tileOrigin = ivec2(gl_WorkGroupID.xy) * SLC_TILE;
    ivec2 pixel = (tileOrigin + local) * interleave + sub;
    bool inside = all(lessThan(pixel, slcSize));

    SlcSurface surface;
    surface.valid = false;
    if (inside) surface = slcDecodeSurface(pixel);
    float depth = surface.valid ? -(view * vec4(surface.position, 1.0)).z : 0.0;

    if (lane == 0u) {
        depthBits[0] = 0x7f7fffffu;
        depthBits[1] = 0u;
        depthBits[2] = 0u;
        depthBits[3] = 0x7f7fffffu;
    }
    barrier();
    if (surface.valid) {
        atomicMin(depthBits[0], floatBitsToUint(depth));
        atomicMax(depthBits[1], floatBitsToUint(depth));
    }
    barrier();
    float minZ = uintBitsToFloat(depthBits[0]), maxZ = uintBitsToFloat(depthBits[1]);
    float halfZ = 0.5 * (minZ + maxZ);
    int myHalf = depth < halfZ ? 0 : 1;
    if (surface.valid) {
        if (myHalf == 0) atomicMax(depthBits[2], floatBitsToUint(depth));
        else atomicMin(depthBits[3], floatBitsToUint(depth));
    }
    barrier();
    bool anyValid = maxZ > 0.0;
    if (lane == 0u && anyValid) {
        // The tile's screen rectangle: the pixel rectangle spanned by its outermost pixels (pixel edges, so
        // every pixel centre is strictly inside), in NDC.
        ivec2 first = tileOrigin * interleave + sub;
        ivec2 last = (tileOrigin + SLC_TILE - 1) * interleave + sub + 1;
        vec2 ndcMin = vec2(first) / vec2(slcSize) * 2.0 - 1.0;
        vec2 ndcMax = vec2(last) / vec2(slcSize) * 2.0 - 1.0;
        // Depth ranges widened by a relative 1e-4 against rounding of the reconstructed positions.
        float maxNear = uintBitsToFloat(depthBits[2]), minFar = uintBitsToFloat(depthBits[3]);
        halfUsed[0] = depthBits[2] != 0u;
        halfUsed[1] = depthBits[3] != 0x7f7fffffu;
        regions[0] = slcMakeRegion(slcFrame.inverseProj, ndcMin, ndcMax, minZ * (1.0 - 1e-4), maxNear * (1.0 + 1e-4));
        regions[1] = slcMakeRegion(slcFrame.inverseProj, ndcMin, ndcMax, minFar * (1.0 - 1e-4), maxZ * (1.0 + 1e-4));
    }
    barrier();

    SlcClassRange range = classRanges[k];
    vec3 sum = vec3(0.0);
    uint positives[2] = uint[2](0u, 0u), evaluated[2] = uint[2](0u, 0u), passed[2] = uint[2](0u, 0u);
    if (anyValid) {
        for (uint kind = 0u; kind < 2u; ++kind) {
            if ((kind == SLC_KIND_DIFFUSE ? slcFrame.shadeDiffuse : slcFrame.shadeGlossy) == 0u) continue;
            uint base = (kind == SLC_KIND_GLOSSY ? slcFrame.glossyBase : 0u) + range.first;
            uint live = kind == SLC_KIND_GLOSSY ? range.liveGlossy : range.liveDiffuse;
            for (uint chunk = 0u; chunk < live; chunk += uint(SLC_TILE_CHUNK)) {
                uint count = min(uint(SLC_TILE_CHUNK), live - chunk);
                for (uint w = lane; w < uint(2 * SLC_TILE_CHUNK_WORDS); w += uint(SLC_GROUP))
                    lists[w / uint(SLC_TILE_CHUNK_WORDS)][w % uint(SLC_TILE_CHUNK_WORDS)] = 0u;
                barrier();
                for (uint i = lane; i < count; i += uint(SLC_GROUP)) {
                    SlcVpl v = vpls[base + chunk + i];
                    for (int h = 0; h < 2; ++h)
                        if (halfUsed[h] && slcVplInRegion(v, view, SLC_BOUND, regions[h]))
                            atomicOr(lists[h][i / 32u], 1u << (i % 32u));
                }
                barrier();
#if SLC_CAPTURE_LISTS
                // Testing aid: every (tile, half) list of this chunk, indexed by the VPL's buffer position.
                if (chunk == 0u) {
                    uint tile = (uint(k) * uint(slcFrame.tileGrid.y) + gl_WorkGroupID.y) * uint(slcFrame.tileGrid.x) +
                                gl_WorkGroupID.x;
                    for (uint w = lane; w < uint(2 * SLC_TILE_CHUNK_WORDS); w += uint(SLC_GROUP)) {
                        uint h = w / uint(SLC_TILE_CHUNK_WORDS), word = w % uint(SLC_TILE_CHUNK_WORDS);
                        tileLists[((tile * 2u + h) * 2u + kind) * uint(SLC_TILE_CHUNK_WORDS) + word] = lists[h][word];
                    }
                }
#endif
                if (surface.valid) {
                    for (uint word = 0u; word < (count + 31u) / 32u; ++word) {
                        uint bits = lists[myHalf][word];
                        while (bits != 0u) {
                            int bit = findLSB(bits);
                            bits &= bits - 1u;
                            SlcEvaluation e = slcEvaluateVpl(vpls[base + chunk + word * 32u + uint(bit)],
                                                             surface.position, surface.normal, slcFrame.delta, true,
                                                             SLC_PIXEL_TESTS != 0);
                            sum += e.irradiance;
                            positives[kind] += 1u;
                            evaluated[kind] += e.evaluated ? 1u : 0u;
                            passed[kind] += e.passed ? 1u : 0u;
                        }
                    }
                }
                barrier();
            }
        }
    }
    if (inside) {
        imageStore(outIrradiance, pixel, vec4(sum, 1.0));
#if SLC_COUNTERS
        uint index = uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL;
        for (uint kind = 0u; kind < 2u; ++kind) {
            counters[index + slcCounterSlot(kind, 0u)] = positives[kind];
            counters[index + slcCounterSlot(kind, 1u)] = passed[kind];
            counters[index + slcCounterSlot(kind, 2u)] = evaluated[kind];
        }
        counters[index + SLC_COUNTER_GEOMETRY] = surface.valid ? 1u : 0u;
#endif
    }
}
