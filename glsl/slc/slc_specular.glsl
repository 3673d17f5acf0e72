// Glossy receivers (Settings::glossyReceivers): the shading passes' second output, L_s (rgba32f at
// SLC_IMAGE_SPECULAR), summed beside E from the same evaluations (slcReceiverSpecular). Programs built
// with SLC_GLOSSY_RECEIVERS 1 declare the image and compute it; without, every function here is empty
// and costs nothing.
#ifndef SLC_SPECULAR_GLSL
#define SLC_SPECULAR_GLSL
#include "slc/slc_surface.glsl"

#ifndef SLC_GLOSSY_RECEIVERS
#define SLC_GLOSSY_RECEIVERS 0
#endif
#if SLC_GLOSSY_RECEIVERS
layout(rgba32f, binding = SLC_IMAGE_SPECULAR) uniform image2D outSpecular;
#endif

// A receiver's lobe, resolved once per pixel.
struct SlcReceiverLobe {
    vec3 normal;
    vec3 towardsViewer;  // ω_v, unit
    float alpha;
    vec3 f0;
};
SlcReceiverLobe slcReceiverLobe(SlcSurface s) {
    SlcReceiverLobe r;
    r.normal = s.normal;
    r.towardsViewer = normalize(slcFrame.viewPosition.xyz - s.position);
    r.alpha = slcClampAlpha(clamp(s.roughness, 0.0, 1.0));
    r.f0 = clamp(s.f0, vec3(0.0), vec3(1.0));
    return r;
}
vec3 slcSpecularOf(SlcEvaluation e, SlcReceiverLobe r) {
#if SLC_GLOSSY_RECEIVERS
    return slcReceiverSpecular(e, r.normal, r.towardsViewer, r.alpha, r.f0);
#else
    return vec3(0.0);
#endif
}
vec3 slcLoadSpecular(ivec2 pixel) {
#if SLC_GLOSSY_RECEIVERS
    return imageLoad(outSpecular, pixel).rgb;
#else
    return vec3(0.0);
#endif
}
void slcStoreSpecular(ivec2 pixel, vec3 specular) {
#if SLC_GLOSSY_RECEIVERS
    imageStore(outSpecular, pixel, vec4(specular, 1.0));
#endif
}
#endif
