// Range pass: one work group per (interleave class, VPL kind). It walks the class's slots in order, in
// chunks of SLC_RANGE_GROUP, compacts the live VPLs with a work-group prefix sum (stable, so the VPL order
// and every sum over it are deterministic), and stores each with the random range of its decoded values
// and ξ = hash(seed, VPL id) (the bound is derived from them where a record is decoded). Shared memory:
// SLC_RANGE_GROUP uints (1 KiB).
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"

layout(local_size_x = SLC_RANGE_GROUP) in;

shared uint scan[SLC_RANGE_GROUP];
shared uint chunkBase;

void main() {
    uint k = gl_WorkGroupID.x;
    uint kind = gl_WorkGroupID.y;
    SlcClassRange range = classRanges[k];
    uint lane = gl_LocalInvocationID.x;
    if (lane == 0u) chunkBase = 0u;
    barrier();
    for (uint start = 0u; start < range.slots; start += uint(SLC_RANGE_GROUP)) {
        uint slot = range.first + start + lane;
        bool inside = start + lane < range.slots;
        SlcPackedVpl p;
        bool live = false;
        if (inside) {
            if (kind == SLC_KIND_GLOSSY)
                p = rawGlossyVpls[slot];
            else
                p = rawDiffuseVpls[slot];
            live = slcPackedLive(p);
        }
        // Inclusive Hillis–Steele scan of the live flags.
        scan[lane] = live ? 1u : 0u;
        barrier();
        for (uint offset = 1u; offset < uint(SLC_RANGE_GROUP); offset <<= 1u) {
            uint add = lane >= offset ? scan[lane - offset] : 0u;
            barrier();
            scan[lane] += add;
            barrier();
        }
        if (live) {
            // The range of the decoded VPL (what every pass evaluates), with its ξ.
            SlcVpl v = slcUnpackVpl(p, slcFrame.seed);
            SlcPackedVpl ranged = slcPackedWithRange(p, slcAssignRange(v, slcFrame.delta, v.wiXi.w).fluxRange.w);
            uint at = range.first + chunkBase + scan[lane] - 1u;
            if (kind == SLC_KIND_GLOSSY)
                glossyVpls[at] = ranged;
            else
                diffuseVpls[at] = ranged;
        }
        barrier();
        if (lane == 0u) chunkBase += scan[SLC_RANGE_GROUP - 1];
        barrier();
    }
    if (lane == 0u) {
        if (kind == SLC_KIND_GLOSSY)
            classRanges[k].liveGlossy = chunkBase;
        else
            classRanges[k].liveDiffuse = chunkBase;
    }
}
