// `clustered` list build, exactly sized in three steps: SLC_CLUSTER_STEP 0 counts each cluster's VPLs,
// 1 scans the counts into offsets (one work group), 2 fills the lists. Counting and filling walk the chunk's
// VPLs in ascending order, so every list is sorted and shading adds terms in `nocull`'s order.
// Clusters: (class k, tile, slice), id = ((k·tilesY + ty)·tilesX + tx)·slices + slice.
#include "common/slc_shared.glsl"
#define SLC_USES_CLASS_RANGES
#include "slc/slc_buffers.glsl"

#ifndef SLC_CLUSTER_STEP
#define SLC_CLUSTER_STEP 0
#endif

layout(std430, binding = SLC_BINDING_CLUSTER_COUNTS) buffer SlcClusterCountBlock { uint clusterCounts[]; };
layout(std430, binding = SLC_BINDING_CLUSTER_OFFSETS) buffer SlcClusterOffsetBlock { uint clusterOffsets[]; };
layout(std430, binding = SLC_BINDING_CLUSTER_LISTS) buffer SlcClusterListBlock { uint clusterLists[]; };
layout(std430, binding = SLC_BINDING_CLUSTER_ENTRIES) readonly buffer SlcClusterEntryBlock { uint entries[]; };

uniform uint clusterCount;    // all classes
uniform uint chunkStart;      // class-local index of the chunk's first VPL
uniform uint chunkSize;       // VPLs per class per chunk (entry stride)
uniform uint kind;

#if SLC_CLUSTER_STEP == 1
layout(local_size_x = SLC_SCAN_GROUP) in;
shared uint partial[SLC_SCAN_GROUP];
void main() {
    uint lane = gl_LocalInvocationID.x;
    uint per = (clusterCount + uint(SLC_SCAN_GROUP) - 1u) / uint(SLC_SCAN_GROUP);
    uint first = min(lane * per, clusterCount), last = min(first + per, clusterCount);
    uint sum = 0u;
    for (uint i = first; i < last; ++i) sum += clusterCounts[i];
    partial[lane] = sum;
    barrier();
    for (uint offset = 1u; offset < uint(SLC_SCAN_GROUP); offset <<= 1u) {
        uint add = lane >= offset ? partial[lane - offset] : 0u;
        barrier();
        partial[lane] += add;
        barrier();
    }
    uint running = partial[lane] - sum;   // exclusive prefix of this segment
    for (uint i = first; i < last; ++i) {
        clusterOffsets[i] = running;
        running += clusterCounts[i];
    }
    if (lane == uint(SLC_SCAN_GROUP) - 1u) clusterOffsets[clusterCount] = partial[lane];
}
#else
layout(local_size_x = SLC_CLUSTER_GROUP) in;
void main() {
    uint cluster = gl_GlobalInvocationID.x;
    if (cluster >= clusterCount) return;
    ivec2 gridSize = slcFrame.tileGrid;
    int slices = slcFrame.clusterSlices;
    uint tiles = uint(gridSize.x * gridSize.y);
    uint slice = cluster % uint(slices);
    uint tile = (cluster / uint(slices)) % tiles;
    uint k = cluster / (uint(slices) * tiles);
    SlcClassRange range = classRanges[k];
    uint live = range.live[kind];
    uint count = live > chunkStart ? min(chunkSize, live - chunkStart) : 0u;
    uint base = k * chunkSize * tiles;
    uint n = 0u;
#if SLC_CLUSTER_STEP == 2
    uint offset = clusterOffsets[cluster];
#endif
    for (uint i = 0u; i < count; ++i) {
        uint entry = (base + i * tiles + tile) * 2u;
        uint touched = entries[entry + 1u];
        if (touched == 0u) continue;
        uint nearSlice = entries[entry] == 0xffffffffu ? 0u : entries[entry];
        uint farSlice = touched >= 2u ? touched - 2u : uint(slices) - 1u;
        if (slice < nearSlice || slice > farSlice) continue;
#if SLC_CLUSTER_STEP == 2
        clusterLists[offset + n] = i;
#endif
        ++n;
    }
#if SLC_CLUSTER_STEP == 0
    clusterCounts[cluster] = n;
#endif
}
#endif
