// `clustered` shading: each pixel finds its cluster (its class's tile of its sub-image pixel, and the log
// slice of its view depth) and evaluates the cluster's list through slcEvaluateVpl, adding to what earlier
// chunks and kinds left in the output (accumulate = true).
#include "common/slc_shared.glsl"
#include "slc/clustered/slc_clustered_layout.glsl"
#define SLC_USES_VPLS
#define SLC_USES_CLASS_RANGES
#define SLC_USES_COUNTERS
#include "slc/slc_buffers.glsl"
#include "slc/slc_surface.glsl"
#include "slc/slc_specular.glsl"

#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform image2D outIrradiance;
layout(std430, binding = SLC_BINDING_CLUSTER_COUNTS) readonly buffer SlcClusterCountBlock { uint clusterCounts[]; };
layout(std430, binding = SLC_BINDING_CLUSTER_OFFSETS) readonly buffer SlcClusterOffsetBlock { uint clusterOffsets[]; };
layout(std430, binding = SLC_BINDING_CLUSTER_LISTS) readonly buffer SlcClusterListBlock { uint clusterLists[]; };

uniform uint chunkStart;
uniform uint kind;
uniform bool accumulate;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    vec3 sum = accumulate ? imageLoad(outIrradiance, pixel).rgb : vec3(0.0);
    vec3 specular = accumulate ? slcLoadSpecular(pixel) : vec3(0.0);
    SlcSurface surface = slcDecodeSurface(pixel);
    uint listed = 0u, evaluated = 0u, passed = 0u;
    if (surface.valid) {
        int k = slcPixelClass(pixel, slcFrame.interleave);
        ivec2 t = (pixel / slcFrame.interleave) / slcFrame.tile;
        float d = -(slcFrame.view * vec4(surface.position, 1.0)).z;
        int slice = slcDepthSlice(d, slcFrame.clusterSliceNear, slcFrame.clusterSliceScale, slcFrame.clusterSlices);
        uint cluster = slcClusterId(k, t, slcFrame.tileGrid, slice, slcFrame.clusterSlices);
        SlcClassRange range = classRanges[k];
        uint base = range.first[kind] + chunkStart;
        uint first = clusterOffsets[cluster], count = clusterCounts[cluster];
        SlcReceiverLobe lobe = slcReceiverLobe(surface, range);
        // The list in runs as long as the ray queue has room; each run's rays after it (without
        // visibility, one run).
        for (uint j = 0u; j < count;) {
            do {
                SlcVpl v = slcLoadVpl(kind, base + clusterLists[first + j++]);
                SlcEvaluation e = slcEvaluateBeforeRay(v, surface, lobe, true, SLC_PIXEL_TESTS != 0, pixel);
                vec3 s = slcSpecularOf(e, lobe);
                evaluated += e.evaluated ? 1u : 0u;
                passed += e.passed ? 1u : 0u;
                if (slcQueueRay(v, e, s)) continue;
                sum += e.irradiance;
                specular += s;
            } while (j < count && slcRayQueueHasRoomFor(1u));
            slcTraceQueuedRays(surface, sum, specular);
        }
        listed = count;
    }
    imageStore(outIrradiance, pixel, vec4(sum, 1.0));
    slcStoreSpecular(pixel, specular);
#if SLC_COUNTERS
    uint index = uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL;
    counters[index + slcCounterSlot(kind, 0u)] += listed;
    counters[index + slcCounterSlot(kind, 1u)] += passed;
    counters[index + slcCounterSlot(kind, 2u)] += evaluated;
    counters[index + SLC_COUNTER_GEOMETRY] = surface.valid ? 1u : 0u;
#if SLC_VISIBILITY
    counters[index + SLC_COUNTER_RAYS] += slcTracedRays;
    counters[index + SLC_COUNTER_BVH_NODES] += slcVisitedNodes;
#endif
#endif
}
