// For the host's RSM pass: include this in the fragment shader that renders the scene from the light into
// slc::Rsm's framebuffer (or four targets of the standard layout), and call slcWriteRsm. It declares the
// four outputs at locations 0–3 and needs nothing of the module (no block, no binding).
//
// The flux of a texel is what reaches its surface through the texel's footprint:
//   spot and point lights (a perspective view of the light, or one face of a cube or atlas of them):
//     Φ = I(ω)·A₁·cos³θ, with I the intensity (W/sr) towards the texel (the spot's falloff included),
//     A₁ the texel's area on the view's image plane at distance 1 and θ the angle between the ray to x
//     and the view's forward axis: A₁·cos³θ is the texel's solid angle;
//   directional lights (an orthographic view): Φ = E·A, with E the irradiance (W/m²) on a plane facing
//     the light and A the texel's world area.
// slc::rsmTexelArea(proj, size) gives A₁ (perspective) or A (orthographic) from the view's projection.
// Empty texels (the clear colour of slc::Rsm) are position.w = 0: no VPL. The normal must face the light's
// side (two-sided surfaces: flip it towards the light).
#ifndef SLC_RSM_WRITE_GLSL
#define SLC_RSM_WRITE_GLSL

layout(location = 0) out vec4 slcRsmOut0;
layout(location = 1) out vec4 slcRsmOut1;
layout(location = 2) out vec4 slcRsmOut2;
layout(location = 3) out vec4 slcRsmOut3;

// Φ for a spot or point light at lightPosition (faceAxis: the forward axis of the view that renders x) of
// intensity I towards x, or, with directional = true, for irradiance E (W/m²) passed as `intensity`.
vec3 slcRsmTexelFlux(bool directional, vec3 x, vec3 lightPosition, vec3 faceAxis, vec3 intensity, float texelArea) {
    if (directional) return intensity * texelArea;
    float c = dot(normalize(x - lightPosition), faceAxis);
    return intensity * texelArea * c * c * c;
}

void slcWriteRsm(vec3 position, vec3 normal, float roughness, vec3 flux, float metallic, vec3 baseColor,
                 float specular) {
    slcRsmOut0 = vec4(position, 1.0);
    slcRsmOut1 = vec4(normal, roughness);
    slcRsmOut2 = vec4(flux, metallic);
    slcRsmOut3 = vec4(baseColor, specular);
}

#endif
