// `clustered` shading: each pixel finds its cluster (its class's tile of its sub-image pixel, and the log
// slice of its view depth) and evaluates the cluster's list through slcEvaluateVpl, adding to what earlier
// chunks and kinds left in the output (accumulate = true).
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"
#include "slc/slc_surface.glsl"

#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform image2D outIrradiance;
layout(std430, binding = 6) readonly buffer SlcClusterCountBlock { uint clusterCounts[]; };
layout(std430, binding = 7) readonly buffer SlcClusterOffsetBlock { uint clusterOffsets[]; };
layout(std430, binding = 8) readonly buffer SlcClusterListBlock { uint clusterLists[]; };

uniform mat4 view;
uniform int interleave;
uniform int tile;
uniform ivec2 gridSize;
uniform int slices;
uniform float sliceNear;
uniform float sliceScale;
uniform uint chunkStart;
uniform uint kind;
uniform uint glossyBase;
uniform float delta;
uniform bool accumulate;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    vec3 sum = accumulate ? imageLoad(outIrradiance, pixel).rgb : vec3(0.0);
    SlcSurface surface = slcDecodeSurface(pixel);
    uint evaluated = 0u, passed = 0u;
    if (surface.valid) {
        int k = pixel.x % interleave + interleave * (pixel.y % interleave);
        ivec2 t = (pixel / interleave) / tile;
        float d = -(view * vec4(surface.position, 1.0)).z;
        int slice = slcDepthSlice(d, sliceNear, sliceScale, slices);
        uint cluster = ((uint(k) * uint(gridSize.y) + uint(t.y)) * uint(gridSize.x) + uint(t.x)) * uint(slices) + uint(slice);
        SlcClassRange range = classRanges[k];
        uint base = (kind == SLC_KIND_GLOSSY ? glossyBase : 0u) + range.first + chunkStart;
        uint first = clusterOffsets[cluster], count = clusterCounts[cluster];
        for (uint j = 0u; j < count; ++j) {
            SlcEvaluation e = slcEvaluateVpl(vpls[base + clusterLists[first + j]], surface.position, surface.normal,
                                             delta, true);
            sum += e.irradiance;
            passed += e.passed ? 1u : 0u;
        }
        evaluated = count;
    }
    imageStore(outIrradiance, pixel, vec4(sum, 1.0));
#if SLC_COUNTERS
    uint index = uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL + (kind == SLC_KIND_GLOSSY ? 0u : 2u);
    counters[index] += evaluated;
    counters[index + 1u] += passed;
    counters[uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL + 4u] = surface.valid ? 1u : 0u;
#endif
}
