// The filter's guide: every pixel's surface through the host's slcDecodeSurface, once per frame, as one
// RGBA32UI texel (slcEncodeSurfaceRecord), so that the filter's taps (2 · (2·radius + 1) a pixel over both
// passes and every output) read one texel each instead of decoding the G-buffer.
//   dispatch over pixels (SLC_PIXEL_GROUP²) ─► the guide (Filter, at SLC_UNIT_FILTER_GUIDE for the filter)
#include "common/slc_shared.glsl"
#include "slc/slc_surface.glsl"

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(rgba32ui, binding = SLC_IMAGE_OUTPUT) uniform writeonly uimage2D outGuide;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    imageStore(outGuide, pixel, slcEncodeSurfaceRecord(slcDecodeSurface(pixel)));
}
