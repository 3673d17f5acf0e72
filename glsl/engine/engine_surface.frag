// Fragment stage of the raster passes, one file with three permutations:
//   (none)          G-buffer: 0 = normal + roughness, 1 = base colour + metallic, 2 = emissive + specular
//   ENGINE_RSM      reflective shadow map into slc::Rsm, through the module's slcWriteRsm and
//                   slcRsmTexelFlux (slc/slc_rsm_write.glsl: the standard layout of slc::FrameInputs::rsm)
//   ENGINE_DEPTH    shadow map: depth only
// Materials are glTF metallic-roughness: factors times textures (base colour and emissive sRGB, decoded by
// the sampler; metallic in B and roughness in G), tangent-space normal maps, alpha MASK.
// Surfaces are two-sided: the normal is turned towards the viewer (the camera, or the light for the RSM).
#include "engine/engine_light.glsl"
#include "engine/engine_shared.glsl"

in vec3 worldPosition;
in vec3 worldNormal;
in vec2 uv;
in vec2 uv1;
in vec4 worldTangent;
in vec4 vertexColor;  // glTF COLOR_0 (1 without), multiplies the base colour and its alpha

uniform vec3 viewerPosition;      // camera or light position; for directional lights a far point
uniform vec3 baseColor;
uniform float baseAlpha;
uniform float metallic;
uniform float roughness;
uniform float specular;
uniform vec3 emissive;
uniform float alphaCutoff;        // < 0: opaque
uniform float normalScale;
uniform ivec4 hasTexture;         // base colour, metallic-roughness, normal, emissive
// Each of those slots is sampled at mat2(uvLinear[i]) · uv + uvOffset[i] (KHR_texture_transform; identity
// without it), uv being its UV set's: TEXCOORD_0, or TEXCOORD_1 where uvSet[i] = 1.
uniform vec4 uvLinear[4];
uniform vec2 uvOffset[4];
uniform ivec4 uvSet;

layout(binding = ENGINE_UNIT_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(binding = ENGINE_UNIT_METALLIC_ROUGHNESS) uniform sampler2D metallicRoughnessTexture;
layout(binding = ENGINE_UNIT_NORMAL_MAP) uniform sampler2D normalTexture;
layout(binding = ENGINE_UNIT_EMISSIVE) uniform sampler2D emissiveTexture;

struct EngineSurface {
    vec3 base;
    float alpha, metallic, roughness;
    vec3 normal;
    vec3 emissive;
};

mat2 slotLinear(int slot) { return mat2(uvLinear[slot].xy, uvLinear[slot].zw); }
vec2 slotUv(int slot) { return slotLinear(slot) * (uvSet[slot] == 1 ? uv1 : uv) + uvOffset[slot]; }

EngineSurface engineSurface(vec3 towardsViewer) {
    EngineSurface s;
    vec4 b = hasTexture.x != 0 ? texture(baseColorTexture, slotUv(0)) : vec4(1.0);
    s.base = baseColor * b.rgb * vertexColor.rgb;
    s.alpha = baseAlpha * b.a * vertexColor.a;
    vec4 mr = hasTexture.y != 0 ? texture(metallicRoughnessTexture, slotUv(1)) : vec4(1.0);
    s.metallic = clamp(metallic * mr.b, 0.0, 1.0);
    s.roughness = clamp(roughness * mr.g, 0.0, 1.0);
    vec3 n = normalize(worldNormal);
    if (dot(n, towardsViewer) < 0.0) n = -n;
    if (hasTexture.z != 0) {
        vec3 t = worldTangent.xyz - n * dot(n, worldTangent.xyz);
        if (dot(t, t) > 1e-12) {
            t = normalize(t);
            vec3 bt = cross(n, t) * (worldTangent.w < 0.0 ? -1.0 : 1.0);
            // A transformed normal map's frame is that of the transformed coordinates, [t bt] · A⁻¹ for
            // uv' = A·uv + o (skipped for the identity, so untransformed maps stay bit for bit).
            mat2 A = slotLinear(2);
            if (A != mat2(1.0) && abs(determinant(A)) > 1e-20) {
                mat2 inv = inverse(A);
                vec3 tu = t * inv[0][0] + bt * inv[0][1], bu = t * inv[1][0] + bt * inv[1][1];
                t = normalize(tu);
                bt = normalize(bu);
            }
            vec3 m = texture(normalTexture, slotUv(2)).xyz * 2.0 - 1.0;
            m.xy *= normalScale;
            vec3 mapped = normalize(t * m.x + bt * m.y + n * max(m.z, 1e-4));
            n = dot(mapped, towardsViewer) > 0.0 ? mapped : n;
        }
    }
    s.normal = n;
    s.emissive = emissive * (hasTexture.w != 0 ? texture(emissiveTexture, slotUv(3)).rgb : vec3(1.0));
    return s;
}

#if defined(ENGINE_DEPTH)
void main() {
    if (alphaCutoff >= 0.0 && engineSurface(vec3(0.0, 0.0, 1.0)).alpha < alphaCutoff) discard;
}
#elif defined(ENGINE_RSM)
uniform float rsmTexelArea;   // spot and point: texel area on the face plane at distance 1; directional: world area
uniform vec3 rsmFaceAxis;     // the face's forward axis (spot: the light direction)
#include "slc/slc_rsm_write.glsl"
void main() {
    EngineSurface s = engineSurface(engineTowardsLight(worldPosition));
    if (alphaCutoff >= 0.0 && s.alpha < alphaCutoff) discard;
    // The intensity towards x (W/sr, the spot's falloff included), or the irradiance of a directional light.
    vec3 intensity = lightRadiance * engineSpotFactor(worldPosition);
    vec3 flux = slcRsmTexelFlux(lightType == ENGINE_LIGHT_DIRECTIONAL, worldPosition, lightPosition, rsmFaceAxis,
                                intensity, rsmTexelArea);
    slcWriteRsm(worldPosition, s.normal, s.roughness, flux, s.metallic, s.base, specular);
}
#else
layout(location = 0) out vec4 outNormal;
layout(location = 1) out vec4 outBase;
layout(location = 2) out vec4 outEmissive;
void main() {
    EngineSurface s = engineSurface(normalize(viewerPosition - worldPosition));
    if (alphaCutoff >= 0.0 && s.alpha < alphaCutoff) discard;
    outNormal = vec4(s.normal, s.roughness);
    outBase = vec4(s.base, s.metallic);
    outEmissive = vec4(s.emissive, specular);
}
#endif
