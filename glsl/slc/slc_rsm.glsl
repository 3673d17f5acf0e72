// The module's view of one RSM texel. The host's RSM is read through slcDecodeRsm(ivec2 texel)
// (ContextDesc::rsmDecodeGlsl, stored as "slc/host_rsm_decode.glsl" and included here); without one the
// module reads the standard layout of FrameInputs::rsm, which slc::Rsm allocates and slcWriteRsm
// (slc_rsm_write.glsl) writes. texel is in [0, FrameInputs::rsmSize): the sites stratify that rectangle.
#ifndef SLC_RSM_GLSL
#define SLC_RSM_GLSL
#include "slc/slc_frame.glsl"

struct SlcRsmTexel {
    bool surface;       // false where the light sees no surface: the texel makes no VPL
    vec3 position;      // world
    vec3 normal;        // world, towards the light's side (a VPL exists only where dot(normal, ω_i) > 0)
    float roughness;    // perceptual roughness r (α = r², clamped to [SLC_ALPHA_MIN, 1])
    vec3 flux;          // Φ (W) arriving at the texel's surface: see slcRsmTexelFlux
    float metallic;
    vec3 baseColor;     // linear
    float specular;     // KHR_materials_specular factor: dielectric F0 = min(0.04·specular, 1)
};

// FrameInputs::rsm[0..3], bound to these units and sampled with sampler 0 (texelFetch).
layout(binding = SLC_UNIT_RSM0 + 0) uniform sampler2D slcRsm0;
layout(binding = SLC_UNIT_RSM0 + 1) uniform sampler2D slcRsm1;
layout(binding = SLC_UNIT_RSM0 + 2) uniform sampler2D slcRsm2;
layout(binding = SLC_UNIT_RSM0 + 3) uniform sampler2D slcRsm3;

// The texel a decode function starts from: no surface, every field defined.
SlcRsmTexel slcDefaultRsmTexel() {
    SlcRsmTexel t;
    t.surface = false;
    t.position = vec3(0.0);
    t.normal = vec3(0.0, 0.0, 1.0);
    t.roughness = 1.0;
    t.flux = vec3(0.0);
    t.metallic = 0.0;
    t.baseColor = vec3(0.0);
    t.specular = 1.0;
    return t;
}

// The standard layout (slc.h, FrameInputs::rsm):
//   rsm[0] RGBA32F  xyz = world position, w = 1 where there is a surface, 0 elsewhere
//   rsm[1] RGBA16F+ xyz = world normal, w = perceptual roughness
//   rsm[2] RGBA32F  rgb = flux Φ arriving at the texel (W), w = metallic
//   rsm[3] RGBA16F+ rgb = base colour (linear), w = specular factor
SlcRsmTexel slcStandardRsmTexel(ivec2 texel) {
    vec4 position = texelFetch(slcRsm0, texel, 0);
    vec4 normalRoughness = texelFetch(slcRsm1, texel, 0);
    vec4 fluxMetallic = texelFetch(slcRsm2, texel, 0);
    vec4 baseSpecular = texelFetch(slcRsm3, texel, 0);
    SlcRsmTexel t;
    t.surface = position.w > 0.0;
    t.position = position.xyz;
    t.normal = normalRoughness.xyz;
    t.roughness = normalRoughness.w;
    t.flux = fluxMetallic.rgb;
    t.metallic = fluxMetallic.w;
    t.baseColor = baseSpecular.rgb;
    t.specular = baseSpecular.w;
    return t;
}

#include "slc/host_rsm_decode.glsl"

// What a decoded texel's site makes: its unit normal, ω_i (towards a spot or point light's position, or
// against a directional light's direction), its diffuse albedo and F0, and whether it makes a diffuse VPL
// and (with glossy VPLs generated) a glossy one. The generator and the importance CDF
// (slc_site_importance.glsl) both decide by it, so the CDF's regions are the VPLs the sites make.
struct SlcTexelVpls {
    vec3 normal, wi, albedo, f0;
    bool diffuse, glossy;
};
SlcTexelVpls slcTexelVpls(SlcRsmTexel t) {
    SlcTexelVpls v;
    v.normal = normalize(t.normal);  // NaN for a zero normal: then no surface below
    v.wi = slcFrame.lightType != SLC_LIGHT_DIRECTIONAL ? normalize(slcFrame.lightPosition.xyz - t.position)
                                                       : -slcFrame.lightDirection.xyz;
    v.albedo = t.baseColor * (1.0 - t.metallic);
    v.f0 = slcF0(t.baseColor, t.metallic, t.specular);
    bool surface = t.surface && dot(v.normal, v.wi) > 0.0;
    v.diffuse = surface && slcMax3(t.flux * v.albedo) > 0.0;
    v.glossy = slcFrame.glossyGenerated != 0u && surface && slcMax3(t.flux * v.f0) > 0.0;
    return v;
}

#endif
