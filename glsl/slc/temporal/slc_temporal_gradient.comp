// Temporal accumulation, step 2 of 3 (only when the light or the scene changed, TemporalChange::Gradient),
// one invocation per block of temporalBlock² pixels: the temporal gradient test. Over the block's pixels
// that have a history, the mean luminance of this frame's output (a K × K block holds every interleave
// class once, so it averages the whole VPL set) is compared with the history's. Each mean's variance comes
// from the spread of its own pixels (v_f, v_h; a VPL close to a wall makes a few pixels of one frame very
// bright, so the history's spikes count as well as the frame's). What the difference Δ holds beyond that
// noise, b² = Δ² − v_f − v_h, estimates the squared change of the lighting there; a history of n frames then
// carries a bias of about n/(n + 1)·b into the blend, against the new frame's noise v_f, and the two are
// equal at n* = v_f / b² (docs/temporal.md). So where the difference is significant (|Δ| beyond
// SLC_TEMPORAL_GRADIENT_Z standard errors) the block's histories are cut to at most n* frames (n* < 1:
// rejected, n = 0), and elsewhere kept whole: a slowly moving light holds still, a jump starts afresh
// where the light went.
#include "common/slc_shared.glsl"
#include "slc/slc_frame.glsl"
#include "slc/temporal/slc_temporal.glsl"

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(rgba32f, binding = SLC_IMAGE_TEMPORAL_FRAME) uniform readonly image2D frameImage;
layout(rgba32f, binding = SLC_IMAGE_TEMPORAL_REPROJECTED) uniform image2D reprojected;

void main() {
    int side = slcFrame.temporalBlock;
    ivec2 origin = ivec2(gl_GlobalInvocationID.xy) * side;
    if (any(greaterThanEqual(origin, slcSize))) return;
    ivec2 end = min(origin + side, slcSize);
    float count = 0.0, sum = 0.0, sum2 = 0.0, history = 0.0, history2 = 0.0;
    for (int y = origin.y; y < end.y; ++y)
        for (int x = origin.x; x < end.x; ++x) {
            vec4 r = imageLoad(reprojected, ivec2(x, y));
            if (r.a <= 0.0) continue;
            float l = slcLuminance(imageLoad(frameImage, ivec2(x, y)).rgb);
            count += 1.0;
            sum += l;
            sum2 += l * l;
            float h = slcLuminance(r.rgb);
            history += h;
            history2 += h * h;
        }
    if (count < 2.0) return;
    float mean = sum / count, historyMean = history / count;
    float frameNoise = max(sum2 / count - mean * mean, 0.0) / (count - 1.0);
    float historyNoise = max(history2 / count - historyMean * historyMean, 0.0) / (count - 1.0);
    float difference = mean - historyMean;
    float noise = frameNoise + historyNoise, change2 = difference * difference - noise;
    if (!(difference * difference > SLC_TEMPORAL_GRADIENT_Z * SLC_TEMPORAL_GRADIENT_Z * noise)) return;
    float most = floor(frameNoise / change2);
    for (int y = origin.y; y < end.y; ++y)
        for (int x = origin.x; x < end.x; ++x) {
            vec4 r = imageLoad(reprojected, ivec2(x, y));
            if (r.a > most) imageStore(reprojected, ivec2(x, y), most >= 1.0 ? vec4(r.rgb, most) : vec4(0.0));
        }
}
