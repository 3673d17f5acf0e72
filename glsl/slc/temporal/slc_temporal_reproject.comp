// Temporal accumulation, step 1 of 3, one invocation per pixel: the last frame's history of one output at
// this frame's receivers. Each receiver is projected with the last frame's view-projection; the four
// history texels around that point are kept where they hold the same receiver (slcSameReceiver) and
// blended bilinearly (a still camera reads its own pixel). Writes, per pixel:
//   reprojected  rgb = the history's mean, a = its frames n (0: none or rejected; −1: no surface here)
// and, built with SLC_TEMPORAL_WRITES_SURFACE (the first output's pass), this frame's receiver records.
#include "common/slc_shared.glsl"
#include "slc/slc_surface.glsl"
#include "slc/temporal/slc_temporal.glsl"

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(binding = SLC_UNIT_TEMPORAL_HISTORY) uniform sampler2D lastHistory;
layout(binding = SLC_UNIT_TEMPORAL_SURFACE) uniform usampler2D lastSurface;
layout(rgba32f, binding = SLC_IMAGE_TEMPORAL_REPROJECTED) uniform writeonly image2D reprojected;
#if SLC_TEMPORAL_WRITES_SURFACE
layout(rgba32ui, binding = SLC_IMAGE_TEMPORAL_SURFACE) uniform writeonly uimage2D surfaceOut;
#endif
// SLC_TEMPORAL_KEEP 0: this output's history is dropped (a reset, or a view-dependent output under a
// moving camera); every receiver starts afresh.

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    SlcSurface s = slcDecodeSurface(pixel);
#if SLC_TEMPORAL_WRITES_SURFACE
    imageStore(surfaceOut, pixel, slcEncodeHistorySurface(s));
#endif
    if (!s.valid) {
        imageStore(reprojected, pixel, vec4(0.0, 0.0, 0.0, -1.0));
        return;
    }
    vec4 sum = vec4(0.0);
    float weights = 0.0;
    if (SLC_TEMPORAL_KEEP != 0) {
        float footprint = slcPixelFootprint(s.position);
        vec2 at = vec2(pixel);  // the last frame's pixel coordinates of the receiver (texel centres integral)
        bool inFront = true;
        if (slcFrame.temporalStill == 0u) {
            vec4 clip = slcFrame.previousViewProj * vec4(s.position, 1.0);
            inFront = clip.w > 0.0;
            at = (clip.xy / clip.w * 0.5 + 0.5) * vec2(slcSize) - 0.5;
        }
        ivec2 base = ivec2(floor(at));
        vec2 f = at - vec2(base);
        for (int tap = 0; tap < 4 && inFront; ++tap) {
            ivec2 offset = ivec2(tap & 1, tap >> 1);
            ivec2 q = base + offset;
            float w = (offset.x == 1 ? f.x : 1.0 - f.x) * (offset.y == 1 ? f.y : 1.0 - f.y);
            if (w <= 0.0 || any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, slcSize))) continue;
            vec4 h = texelFetch(lastHistory, q, 0);
            if (h.a <= 0.0 || !slcSameReceiver(texelFetch(lastSurface, q, 0), s, footprint)) continue;
            sum += w * h;
            weights += w;
        }
    }
    // Less than a tenth of the footprint's weight left: the receiver is new (disoccluded), start afresh.
    imageStore(reprojected, pixel, weights > 0.1 ? sum / weights : vec4(0.0));
}
