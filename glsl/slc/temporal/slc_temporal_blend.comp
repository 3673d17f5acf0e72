// Temporal accumulation, step 3 of 3, one invocation per pixel: this frame joins the history. With n
// frames reprojected, the mean becomes H + (x − H) / m with m = min(n + 1, historyCap): the running mean
// of every frame while the history is shorter than the cap (so a still view converges as 1/n), an
// exponential average of weight 1/cap beyond it. A pixel without a history takes the frame as it is, bit
// for bit (the first frame of an accumulation is the frame without accumulation). Writes the history
// (rgb mean, a = m; 0 where there is no surface) and the mean into the output, which the filter then reads.
#include "common/slc_shared.glsl"
#include "slc/slc_frame.glsl"

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(rgba32f, binding = SLC_IMAGE_TEMPORAL_FRAME) uniform image2D frameImage;
layout(rgba32f, binding = SLC_IMAGE_TEMPORAL_REPROJECTED) uniform readonly image2D reprojected;
layout(rgba32f, binding = SLC_IMAGE_TEMPORAL_HISTORY) uniform writeonly image2D history;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    vec4 r = imageLoad(reprojected, pixel);
    if (r.a < 0.0) {
        imageStore(history, pixel, vec4(0.0));
        return;
    }
    vec4 x = imageLoad(frameImage, pixel);
    if (r.a <= 0.0) {
        imageStore(history, pixel, vec4(x.rgb, 1.0));
        return;
    }
    float m = min(r.a + 1.0, slcFrame.historyCap);
    vec3 mean = r.rgb + (x.rgb - r.rgb) / m;
    imageStore(history, pixel, vec4(mean, m));
    imageStore(frameImage, pixel, vec4(mean, x.a));
}
