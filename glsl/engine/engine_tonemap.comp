// Exposure, ACES filmic curve (Narkowicz's fit) and the sRGB transfer function, to RGBA8.
#include "engine/engine_shared.glsl"

layout(local_size_x = ENGINE_GROUP, local_size_y = ENGINE_GROUP) in;
layout(rgba8, binding = ENGINE_IMAGE_DISPLAY) uniform writeonly image2D outDisplay;
layout(binding = ENGINE_UNIT_SOURCE) uniform sampler2D radiance;
uniform ivec2 size;
uniform float exposure;

vec3 aces(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
vec3 srgb(vec3 c) {
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, size))) return;
    vec3 c = texelFetch(radiance, pixel, 0).rgb * exposure;
    imageStore(outDisplay, pixel, vec4(srgb(aces(max(c, vec3(0.0)))), 1.0));
}
