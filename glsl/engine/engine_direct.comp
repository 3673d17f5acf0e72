// Direct light of the G-buffer pixels: Lambert diffuse ρ/π plus GGX specular (height-correlated Smith,
// Schlick Fresnel, the shared header's functions), times the light's irradiance and a 3 × 3 PCF shadow
// test; plus emission. Writes linear radiance.
#include "common/slc_shared.glsl"
#include "engine/engine_light.glsl"
#include "engine/engine_shared.glsl"

layout(local_size_x = ENGINE_GROUP, local_size_y = ENGINE_GROUP) in;
layout(rgba32f, binding = ENGINE_IMAGE_DIRECT) uniform writeonly image2D outRadiance;

layout(binding = ENGINE_UNIT_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(binding = ENGINE_UNIT_GBUFFER_BASE) uniform sampler2D gbufferBase;
layout(binding = ENGINE_UNIT_GBUFFER_EMISSIVE) uniform sampler2D gbufferEmissive;
layout(binding = ENGINE_UNIT_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;
layout(binding = ENGINE_UNIT_SHADOW_MAP) uniform sampler2DShadow shadowMap;

uniform mat4 inverseViewProj;
// Shadow-map faces: one for spot and directional lights; six for point lights (+x, −x, +y, −y, +z, −z),
// packed in a 3 × 2 atlas. Rect = (offset, size) of the face in atlas UV.
uniform mat4 lightFaceViewProj[6];
uniform vec4 lightFaceRect[6];
uniform int lightFaceCount;
uniform vec3 cameraPosition;
uniform ivec2 size;
uniform float shadowBias;   // in shadow-map depth units, scaled by the slope

int faceOf(vec3 x) {
    if (lightFaceCount == 1) return 0;
    vec3 d = x - lightPosition, a = abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0.0 ? 2 : 3;
    return d.z >= 0.0 ? 4 : 5;
}

float shadowFactor(vec3 x, vec3 n, vec3 l) {
    int face = faceOf(x);
    vec4 clip = lightFaceViewProj[face] * vec4(x + n * 0.002, 1.0);
    vec3 p = clip.xyz / clip.w * 0.5 + 0.5;
    if (any(lessThan(p, vec3(0.0))) || any(greaterThan(p, vec3(1.0))))
        return lightType == ENGINE_LIGHT_DIRECTIONAL ? 1.0 : 0.0;
    float slope = clamp(sqrt(max(1.0 - dot(n, l) * dot(n, l), 0.0)) / max(dot(n, l), 0.05), 0.0, 20.0);
    float reference = p.z - shadowBias * (1.0 + slope);
    vec2 texel = 1.0 / vec2(textureSize(shadowMap, 0));
    vec4 rect = lightFaceRect[face];
    vec2 lo = rect.xy + texel * 0.5, hi = rect.xy + rect.zw - texel * 0.5;
    vec2 centre = rect.xy + p.xy * rect.zw;
    float lit = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x2 = -1; x2 <= 1; ++x2)
            lit += texture(shadowMap, vec3(clamp(centre + vec2(x2, y) * texel, lo, hi), reference));
    return lit / 9.0;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, size))) return;
    float depth = texelFetch(gbufferDepth, pixel, 0).r;
    if (depth == ENGINE_DEPTH_BACKGROUND) {
        imageStore(outRadiance, pixel, vec4(0.0, 0.0, 0.0, 1.0));
        return;
    }
    vec2 ndc = (vec2(pixel) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec4 world = inverseViewProj * vec4(ndc, depth, 1.0);  // NDC z = depth (engine_shared.glsl)
    vec3 x = world.xyz / world.w;
    vec4 normalRoughness = texelFetch(gbufferNormal, pixel, 0);
    vec4 baseMetallic = texelFetch(gbufferBase, pixel, 0);
    vec4 emissiveSpecular = texelFetch(gbufferEmissive, pixel, 0);
    vec3 n = normalize(normalRoughness.xyz);
    vec3 v = normalize(cameraPosition - x);
    vec3 l = engineTowardsLight(x);
    float nl = dot(n, l);
    vec3 radiance = emissiveSpecular.rgb;
    if (nl > 0.0) {
        float metallic = baseMetallic.w;
        vec3 albedo = baseMetallic.rgb * (1.0 - metallic);
        vec3 f0 = slcF0(baseMetallic.rgb, metallic, emissiveSpecular.w);
        float alpha = slcClampAlpha(normalRoughness.w);
        // f_spec·cos θ_l, by symmetry the same expression as a glossy VPL's intensity with Φ = 1.
        vec3 specularCos = slcMax3(f0) > 0.0 ? slcGlossyIntensity(n, v, l, alpha, f0, vec3(1.0)) : vec3(0.0);
        vec3 brdfCos = albedo / SLC_PI * nl + specularCos;
        radiance += brdfCos * engineLightIrradiance(x) * shadowFactor(x, n, l);
    }
    imageStore(outRadiance, pixel, vec4(radiance, 1.0));
}
