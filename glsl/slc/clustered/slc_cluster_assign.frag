// `clustered` assignment [Örtegren & Persson 2016]: a fragment is one (proxy triangle, cluster tile). The
// triangle is clipped to the tile's frustum (its four side planes through the eye) and the clipped part's
// view-depth range gives slices; front faces lower the VPL's near slice in the tile, back faces raise its
// far slice. An entry touched without front faces starts at slice 0 (the eye is inside the proxy); one
// without back faces ends at the last slice. Per (VPL, tile) entry: [2i] = near (atomicMin, init ~0u),
// [2i + 1] = 0 untouched, 1 touched, far + 2 (atomicMax).
#include "common/slc_shared.glsl"
#include "slc/clustered/slc_clustered_layout.glsl"
#include "slc/slc_frame.glsl"

#ifndef SLC_COVERAGE_TEST
#define SLC_COVERAGE_TEST 0
#endif

layout(std430, binding = SLC_BINDING_CLUSTER_ENTRIES) buffer SlcClusterEntryBlock { uint entries[]; };

uniform mat4 inverseClassProj;   // cluster-grid NDC → view space
uniform uint entryBase;          // first entry of this draw's class (and chunk)

flat in uint triangleVpl;
flat in vec3 triangleView[3];
flat in vec4 triangleBox;
flat in uint triangleFront;

vec3 rayAt(vec2 ndc) {
    vec4 p = inverseClassProj * vec4(ndc, -1.0, 1.0);
    vec3 q = p.xyz / p.w;
    return q / (-q.z);
}

int sliceOf(float d) { return slcDepthSlice(d, slcFrame.clusterSliceNear, slcFrame.clusterSliceScale, slcFrame.clusterSlices); }

void main() {
    ivec2 tile = ivec2(gl_FragCoord.xy);
    ivec2 gridSize = slcFrame.tileGrid;
    vec2 ndcMin = vec2(tile) / vec2(gridSize) * 2.0 - 1.0;
    vec2 ndcMax = vec2(tile + 1) / vec2(gridSize) * 2.0 - 1.0;
    // AABB discard of the emulation's overshoot: the cell must overlap the triangle's box.
    if (any(greaterThan(ndcMin, triangleBox.zw)) || any(lessThan(ndcMax, triangleBox.xy))) discard;
#if SLC_COVERAGE_TEST
    // Testing aid: the raster coverage itself (emulated or hardware), before the exact clipping.
    atomicMax(entries[entryBase + uint(tile.y * gridSize.x + tile.x)], 1u);
    return;
#endif

    // Clip the triangle against the tile frustum's four planes (Sutherland–Hodgman, at most 7 vertices).
    vec3 rays[4] = vec3[4](rayAt(ndcMin), rayAt(vec2(ndcMax.x, ndcMin.y)), rayAt(ndcMax), rayAt(vec2(ndcMin.x, ndcMax.y)));
    vec3 centre = 0.25 * (rays[0] + rays[1] + rays[2] + rays[3]);
    vec3 poly[8];
    int count = 3;
    for (int i = 0; i < 3; ++i) poly[i] = triangleView[i];
    for (int plane = 0; plane < 4 && count > 0; ++plane) {
        vec3 n = cross(rays[plane], rays[(plane + 1) % 4]);
        if (dot(n, centre) < 0.0) n = -n;
        // A relative slack keeps triangles touching the plane (tiles share their planes).
        float slack = 1e-5 * length(n);
        vec3 clipped[8];
        int kept = 0;
        for (int i = 0; i < count; ++i) {
            vec3 a = poly[i], b = poly[(i + 1) % count];
            float da = dot(n, a) + slack * length(a), db = dot(n, b) + slack * length(b);
            if (da >= 0.0 && kept < 8) clipped[kept++] = a;
            if ((da >= 0.0) != (db >= 0.0) && kept < 8) clipped[kept++] = mix(a, b, da / (da - db));
        }
        count = kept;
        for (int i = 0; i < count; ++i) poly[i] = clipped[i];
    }
    if (count == 0) discard;
    float dMin = 1e30, dMax = 0.0;
    for (int i = 0; i < count; ++i) {
        dMin = min(dMin, -poly[i].z);
        dMax = max(dMax, -poly[i].z);
    }
    uint entry = (entryBase + triangleVpl * uint(gridSize.x * gridSize.y) + uint(tile.y * gridSize.x + tile.x)) * 2u;
    if (triangleFront != 0u) {
        atomicMin(entries[entry], uint(sliceOf(dMin)));
        atomicMax(entries[entry + 1u], 1u);
    } else {
        atomicMax(entries[entry + 1u], uint(sliceOf(dMax)) + 2u);
    }
}
