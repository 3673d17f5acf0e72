// Re-interleaves the raster methods' per-class sub-images (layer k = class k) into the output E.
#include "common/slc_shared.glsl"
#define SLC_USES_COUNTERS
#include "slc/slc_surface.glsl"
#include "slc/slc_specular.glsl"

#ifndef SLC_COUNTERS
#define SLC_COUNTERS 0
#endif
#include "slc/slc_buffers.glsl"

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform writeonly image2D outIrradiance;
layout(binding = SLC_UNIT_PASS_INPUT) uniform sampler2DArray subImages;
#if SLC_GLOSSY_RECEIVERS
layout(binding = SLC_UNIT_SPECULAR_INPUT) uniform sampler2DArray specularSubImages;
#endif

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    int k = slcPixelClass(pixel, slcFrame.interleave);
    vec3 e = texelFetch(subImages, ivec3(pixel / slcFrame.interleave, k), 0).rgb;
    imageStore(outIrradiance, pixel, vec4(e, 1.0));
#if SLC_GLOSSY_RECEIVERS
    slcStoreSpecular(pixel, texelFetch(specularSubImages, ivec3(pixel / slcFrame.interleave, k), 0).rgb);
#endif
#if SLC_COUNTERS
    counters[uint(pixel.y * slcSize.x + pixel.x) * SLC_COUNTERS_PER_PIXEL + SLC_COUNTER_GEOMETRY] = slcDecodeSurface(pixel).valid ? 1u : 0u;
#endif
}
