// Final radiance = direct + (ρ/π)·E [+ L_s], with ρ = base colour × (1 − metallic): the diffuse part is E's,
// and with glossy receivers (specularEnabled) the module's L_s adds the receivers' GGX lobes. Also writes
// the indirect radiance alone.
#include "common/slc_shared.glsl"
#include "engine/engine_shared.glsl"

layout(local_size_x = ENGINE_GROUP, local_size_y = ENGINE_GROUP) in;
layout(rgba32f, binding = ENGINE_IMAGE_FINAL) uniform writeonly image2D outFinal;
layout(rgba32f, binding = ENGINE_IMAGE_INDIRECT) uniform writeonly image2D outIndirect;
layout(binding = ENGINE_UNIT_COMPOSITE_DIRECT) uniform sampler2D direct;
layout(binding = ENGINE_UNIT_COMPOSITE_IRRADIANCE) uniform sampler2D irradiance;
layout(binding = ENGINE_UNIT_COMPOSITE_BASE) uniform sampler2D gbufferBase;
layout(binding = ENGINE_UNIT_COMPOSITE_SPECULAR) uniform sampler2D specular;
uniform ivec2 size;
uniform bool indirectEnabled;
uniform bool specularEnabled;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, size))) return;
    vec4 baseMetallic = texelFetch(gbufferBase, pixel, 0);
    vec3 rho = baseMetallic.rgb * (1.0 - baseMetallic.w);
    vec3 indirect = indirectEnabled ? rho / SLC_PI * texelFetch(irradiance, pixel, 0).rgb : vec3(0.0);
    if (indirectEnabled && specularEnabled) indirect += texelFetch(specular, pixel, 0).rgb;
    imageStore(outIndirect, pixel, vec4(indirect, 1.0));
    imageStore(outFinal, pixel, vec4(texelFetch(direct, pixel, 0).rgb + indirect, 1.0));
}
