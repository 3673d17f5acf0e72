// Re-interleaves the raster methods' per-class sub-images (layer k = class k) into the output E.
#include "common/slc_shared.glsl"
#include "slc/slc_surface.glsl"

#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif
#include "slc/slc_buffers.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform writeonly image2D outIrradiance;
layout(binding = 9) uniform sampler2DArray subImages;
uniform int interleave;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    int k = pixel.x % interleave + interleave * (pixel.y % interleave);
    vec3 e = texelFetch(subImages, ivec3(pixel / interleave, k), 0).rgb;
    imageStore(outIrradiance, pixel, vec4(e, 1.0));
#if SLC_COUNTERS
    counters[uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL + 4u] = slcDecodeSurface(pixel).valid ? 1u : 0u;
#endif
}
