// The RSM's importance sums for SiteSampling::Importance, in two passes (SLC_SITE_CDF_PASS), into one
// RGBA32F image of (max(W, H) + 1) × (H + 1) texels for a W × H RSM rectangle (xyz = slcSiteImportance's
// Σw over G, Σw over D, |G|; w unused):
//   pass 0, one invocation per row y:  texel (x, y) = Σ_{x' < x} of texel (x', y) for x = 0 .. W (the row's
//                                      exclusive prefix sums; x = W holds the row's totals)
//   pass 1, one invocation:            texel (y, H) = Σ_{y' < y} row totals(y') for y = 0 .. H (y = H: the
//                                      whole RSM's)
// The generator turns them into the CDF of slcSiteMass (a linear function of the sums) and inverts it by
// binary search. Serial sums: no work-group barrier (on llvmpipe a barrier suspends every SIMD block of a group).
#include "common/slc_shared.glsl"
#include "slc/slc_rsm.glsl"
#include "slc/slc_site_importance.glsl"

#ifndef SLC_SITE_CDF_PASS
#define SLC_SITE_CDF_PASS 0
#endif

layout(local_size_x = SLC_RANGE_GROUP) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform image2D siteSums;

void main() {
    ivec2 rsmSize = ivec2(slcFrame.rsmWidth, slcFrame.rsmHeight);
#if SLC_SITE_CDF_PASS == 0
    int y = int(gl_GlobalInvocationID.x);
    if (y >= rsmSize.y) return;
    vec3 sum = vec3(0.0);
    for (int x = 0; x < rsmSize.x; ++x) {
        imageStore(siteSums, ivec2(x, y), vec4(sum, 0.0));
        SlcRsmTexel t = slcDecodeRsm(ivec2(x, y));
        sum += slcSiteImportance(t, slcTexelVpls(t));
    }
    imageStore(siteSums, ivec2(rsmSize.x, y), vec4(sum, 0.0));
#else
    if (gl_GlobalInvocationID.x != 0u) return;
    vec3 sum = vec3(0.0);
    for (int y = 0; y < rsmSize.y; ++y) {
        imageStore(siteSums, ivec2(y, rsmSize.y), vec4(sum, 0.0));
        sum += imageLoad(siteSums, ivec2(rsmSize.x, y)).xyz;
    }
    imageStore(siteSums, ivec2(rsmSize.y, rsmSize.y), vec4(sum, 0.0));
#endif
}
