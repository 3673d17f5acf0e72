// The viewer's debug views into an RGBA8 image: VIEW_MODE 0 = an RGBA8 texture as is, 1 = linear radiance
// through exposure + ACES + sRGB, 2 = a unit normal as 0.5 + 0.5·n, 3 = an RGB value as is, 4 = one channel
// (channel) as grey, 5 = the camera's reversed window depth (engine_shared.glsl), contrast-stretched.
#include "engine/engine_shared.glsl"

layout(local_size_x = ENGINE_GROUP, local_size_y = ENGINE_GROUP) in;
layout(rgba8, binding = ENGINE_IMAGE_DISPLAY) uniform writeonly image2D outView;
layout(binding = ENGINE_UNIT_SOURCE) uniform sampler2D source;
uniform ivec2 size;
uniform int mode;
uniform int channel;
uniform float exposure;

vec3 aces(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
vec3 srgb(vec3 c) { return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c)); }

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, size))) return;
    vec4 v = texelFetch(source, pixel, 0);
    vec3 c;
    if (mode == 0) c = v.rgb;
    else if (mode == 1) c = srgb(aces(max(v.rgb * exposure, vec3(0.0))));
    else if (mode == 2) c = 0.5 + 0.5 * v.xyz;
    else if (mode == 3) c = srgb(clamp(v.rgb, 0.0, 1.0));
    else if (mode == 4) c = vec3(clamp(v[channel], 0.0, 1.0));
    else c = vec3(clamp(64.0 * v.r, 0.0, 1.0));  // reversed depth ≈ znear / distance; the background is 0
    imageStore(outView, pixel, vec4(c, 1.0));
}
