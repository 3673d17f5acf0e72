// VPL generation: one invocation per VPL slot. Slot s belongs to interleave class k and samples RSM site
// slotSites[s] (a fixed shuffle keyed on the VPL seed); the site is one stratum of a gridX × gridY grid over
// the RSM, jittered by hash(vplSeed, site). It writes a live diffuse VPL to rawDiffuseVpls[s] and, when the
// scene has glossy surfaces, a live glossy VPL to rawGlossyVpls[s], and sets their bits in the range pass's
// live masks (slcRangeMaskWord); zero-flux VPLs are neither written nor marked.
#include "common/slc_shared.glsl"
#define SLC_USES_RAW_VPLS
#define SLC_USES_CLASS_RANGES
#define SLC_USES_SLOT_SITES
#define SLC_USES_RANGE_WORDS
#include "slc/slc_buffers.glsl"
#include "slc/slc_rsm.glsl"
#include "slc/slc_site_importance.glsl"

layout(local_size_x = SLC_GENERATE_GROUP) in;
layout(binding = SLC_UNIT_SITE_CDF) uniform sampler2D siteSums;  // SiteSampling::Importance (slc_site_cdf.comp)

vec3 sumsAt(int x, int y) { return texelFetch(siteSums, ivec2(x, y), 0).xyz; }

// SiteSampling::Importance: the texel a stratified uv maps to through the RSM's CDF of slcSiteMass: the row
// by the marginal CDF (uv.y), then the column by the row's (uv.x), each a binary search of a monotone prefix
// sum. Returns the texel; `scales` are the regions' a_G, a_D and `whole` the RSM's mass, for its pdf.
ivec2 warpSite(vec2 uv, ivec2 size, out vec2 scales, out float whole) {
    float texels = float(size.x * size.y);
    scales = slcSiteRegionScales(sumsAt(size.y, size.y), texels);
    whole = slcSiteMass(sumsAt(size.y, size.y), texels, scales, texels);
    float target = uv.y * whole;
    int lo = 0, hi = size.y;  // the last row r whose rows above hold at most the target's mass
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (slcSiteMass(sumsAt(mid, size.y), float(size.x * mid), scales, texels) <= target) lo = mid;
        else hi = mid;
    }
    int row = lo;
    target = uv.x * slcSiteMass(sumsAt(size.x, row), float(size.x), scales, texels);
    lo = 0, hi = size.x;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (slcSiteMass(sumsAt(mid, row), float(mid), scales, texels) <= target) lo = mid;
        else hi = mid;
    }
    return ivec2(lo, row);
}

// The class whose run holds the slot: runs by position (classSlots), position p of q or q + 1 slots.
uint classOfSlot(uint slot) {
    uint siteCount = slcFrame.siteCount, classCount = slcFrame.classCount;
    uint q = siteCount / classCount, rem = siteCount % classCount;
    uint big = rem * (q + 1u);
    uint p = slot < big ? slot / (q + 1u) : rem + (slot - big) / q;
    return uint(slcClassAtPosition(int(p), slcFrame.interleave, slcFrame.glossyInterleave));
}

void main() {
    uint siteCount = slcFrame.siteCount, vplSeed = slcFrame.vplSeed;
    ivec2 siteGrid = slcFrame.siteGrid;
    uint slot = slcSpreadIndex(gl_GlobalInvocationID.x, gl_GlobalInvocationID.y, gl_NumWorkGroups.x * gl_WorkGroupSize.x);
    if (slot >= siteCount) return;
    uint site = slotSites[slot];
    uint k = classOfSlot(slot);
    SlcClassRange range = classRanges[k];

    ivec2 rsmSize = ivec2(slcFrame.rsmWidth, slcFrame.rsmHeight);
    uvec2 cell = uvec2(site % uint(siteGrid.x), site / uint(siteGrid.x));
    vec2 jitter = vec2(slcUnitFloat(slcHash2(vplSeed, site * 2u)), slcUnitFloat(slcHash2(vplSeed, site * 2u + 1u)));
    vec2 uv = (vec2(cell) + jitter) / vec2(siteGrid);
    ivec2 texel = clamp(ivec2(uv * vec2(rsmSize)), ivec2(0), rsmSize - 1);
    // Each site stands for rsmTexels / siteCount texels; with importance sampling for 1 / (siteCount · pdf).
    float texelsPerSite = float(rsmSize.x * rsmSize.y) / float(siteCount);
    vec2 at = uv * vec2(rsmSize);  // the sample's place in texels (the patch's centre)
    vec2 scales = vec2(0.0);
    float whole = 0.0;
    if (slcFrame.siteImportance != 0u) {
        texel = warpSite(uv, rsmSize, scales, whole);
        at = vec2(texel) + 0.5;
    }

    SlcRsmTexel t = slcDecodeRsm(texel);
    SlcTexelVpls made = slcTexelVpls(t);
    if (slcFrame.siteImportance != 0u)
        texelsPerSite = whole / (float(siteCount) * slcSiteMass(slcSiteImportance(t, made), 1.0, scales, float(rsmSize.x * rsmSize.y)));

    // Its class's VPLs stand for all sites (a glossy VPL's class is its glossy group).
    vec3 flux = t.flux * (texelsPerSite * (float(siteCount) / float(range.slots[SLC_KIND_DIFFUSE])));
    vec3 wi = made.wi;

    SlcVpl v;
    v.positionKind = vec4(t.position, float(SLC_KIND_DIFFUSE));
    v.normalSite = vec4(made.normal, float(site));
    v.wiXi = vec4(wi, 1.0);
    v.fluxRange = vec4(flux, 0.0);
    v.albedoAlpha = vec4(made.albedo, slcClampAlpha(t.roughness));
    v.f0 = vec4(made.f0, 0.0);
    // Live VPLs only: their records, and their bits in the range pass's masks (cleared before this pass).
    uint i = slot - range.first[SLC_KIND_DIFFUSE];
    uint maskWord = slcRangeMaskWord(k, SLC_KIND_DIFFUSE, i / 32u, slcFrame.classWords);
    if (made.diffuse) {
        slcStoreRawVpl(SLC_KIND_DIFFUSE, slot, slcPackVpl(v, true));
        atomicOr(rangeWords[maskWord], 1u << (i % 32u));
    }
    vec3 glossyFlux = t.flux * (texelsPerSite * (float(siteCount) / float(range.slots[SLC_KIND_GLOSSY])));
    if (made.glossy) {
        v.positionKind.w = float(SLC_KIND_GLOSSY);
        v.fluxRange.xyz = glossyFlux;
        if (slcFrame.glossyPatch != 0u) {
            // The lobe of the patch the site stands for: its stratum cell (shrunk by √n over an accumulation's
            // n frames, whose sites together stand for n times as many, smaller patches), around the sample.
            // (Patches of K × K cells, what a class's VPL stands for, widen the lobes so much that the energy
            // they send past the receivers makes the mean 19 % dark on caustic.)
            // With importance sampling the patch is the square of the texels the site stands for.
            vec2 halfPatch = slcFrame.siteImportance != 0u
                ? vec2(0.5 * sqrt(texelsPerSite / slcFrame.patchFrames))
                : 0.5 * vec2(rsmSize) / (vec2(siteGrid) * sqrt(slcFrame.patchFrames));
            // The texels whose centres lie in the patch: one texel (the sample's) once a cell is a texel.
            ivec2 lo = clamp(ivec2(ceil(at - halfPatch - 0.5)), ivec2(0), rsmSize - 1);
            ivec2 hi = clamp(ivec2(ceil(at + halfPatch - 0.5)) - 1, lo, rsmSize - 1);
            ivec2 stride = max((hi - lo + SLC_PATCH_TAPS_PER_SIDE) / SLC_PATCH_TAPS_PER_SIDE, ivec2(1));
            vec3 sum = vec3(0.0);
            float weights = 0.0;
            // A patch of the sample's texel alone is the point VPL, bit for bit.
            bool onlySample = all(equal(lo, hi));
            for (int y = lo.y; y <= hi.y && !onlySample; y += stride.y)
                for (int x = lo.x; x <= hi.x; x += stride.x) {
                    SlcRsmTexel p = slcDecodeRsm(ivec2(x, y));
                    if (!p.surface || !(dot(p.normal, p.normal) > 0.0)) continue;
                    // Weighted by what the texel reflects glossily, so a patch's unlit or matte texels do not bend it.
                    float w = slcMax3(p.flux * slcF0(p.baseColor, p.metallic, p.specular));
                    sum += w * normalize(p.normal);
                    weights += w;
                }
            float sumLength = weights > 0.0 ? sqrt(dot(sum, sum)) : 0.0;
            if (sumLength > 0.0) {
                vec3 mean = sum / sumLength;
                // A mean normal that turns the lobe below the horizon of ω_i keeps the sample's normal.
                if (dot(mean, wi) > 0.0) v.normalSite.xyz = mean;
                v.albedoAlpha.w = slcPatchAlpha(v.albedoAlpha.w, sumLength / weights);
            }
        }
        slcStoreRawVpl(SLC_KIND_GLOSSY, slot, slcPackVpl(v, true));
        // The group's masks are its canonical class's.
        uint g = uint(slcCanonicalClass(int(k), slcFrame.interleave, slcFrame.glossyInterleave));
        uint j = slot - range.first[SLC_KIND_GLOSSY];
        atomicOr(rangeWords[slcRangeMaskWord(g, SLC_KIND_GLOSSY, j / 32u, slcFrame.classWords)], 1u << (j % 32u));
    }
}
