// Cross-bilateral filter of the irradiance E, one axis per pass (SLC_FILTER_AXIS 0 = x, 1 = y), guided by
// the G-buffer through the frame's guide (slc_filter_guide.comp: each pixel's slcDecodeSurface, once). Radius `radius` ≥ K, so the (2·radius + 1)² footprint averages
// every one of the K×K interleave classes. Weights: spatial Gaussian (σ = radius/2, truncated at the
// radius), an edge weight, normal max(0, n·n')^16. Background pixels neither receive nor give. The edge
// weight (FilterEdge): built with SLC_FILTER_PLANE, exp(−(h / (σ_p·f))²) with h the neighbour's distance
// from the pixel's tangent plane and f the pixel's footprint (slcPixelFootprint), which stays open along a
// grazing floor, whose neighbouring rows lie many depth steps apart but on one plane; without it, the depth
// weight exp(−(Δd / (σ_d·d))²), which shuts between those rows and leaves the K row classes unaveraged
// (horizontal bands).
// Built with SLC_FILTER_TEMPORAL (an accumulated output), the spatial σ narrows once the pixel's history n
// (at SLC_UNIT_TEMPORAL_HISTORY) passes temporalFilterFull frames (σ · (n / n_0)^(−SLC_TEMPORAL_FILTER_FALLOFF)),
// so the accumulated mean converges to the truth and not to the filter's bias; below n_0 it is the plain filter.
#include "common/slc_shared.glsl"
#include "slc/slc_surface.glsl"

#ifndef SLC_FILTER_AXIS
#define SLC_FILTER_AXIS 0
#endif
// Built with SLC_FILTER_SPLIT (split kinds): the glossy VPLs' part (at SLC_UNIT_GLOSSY_PART_INPUT) is
// filtered in the same passes at its own radius max(K_g, SLC_FILTER_MIN_RADIUS) ≤ the radius, from the
// same edge weights: the x pass writes it at SLC_IMAGE_GLOSSY_OUTPUT, the y pass adds it to E.
#ifndef SLC_FILTER_SPLIT
#define SLC_FILTER_SPLIT 0
#endif

// The normal weight max(0, n·n')^(2^SLC_FILTER_NORMAL_SQUARINGS), by squaring.
float slcFilterNormalWeight(float cosine) {
    float c = max(cosine, 0.0);
    for (int i = 0; i < SLC_FILTER_NORMAL_SQUARINGS; ++i) c *= c;
    return c;
}

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;
layout(rgba32f, binding = SLC_IMAGE_OUTPUT) uniform writeonly image2D outFiltered;
layout(binding = SLC_UNIT_FILTER_GUIDE) uniform usampler2D guide;
#if SLC_FILTER_SPLIT
layout(binding = SLC_UNIT_GLOSSY_PART_INPUT) uniform sampler2D inGlossyPart;
#if SLC_FILTER_AXIS == 0
layout(rgba32f, binding = SLC_IMAGE_GLOSSY_OUTPUT) uniform writeonly image2D outGlossyFiltered;
#endif
#if SLC_FILTER_TEMPORAL
layout(binding = SLC_UNIT_GLOSSY_TEMPORAL_HISTORY) uniform sampler2D glossyHistoryFrames;
#endif
#endif
layout(binding = SLC_UNIT_PASS_INPUT) uniform sampler2D inIrradiance;
#if SLC_FILTER_TEMPORAL
layout(binding = SLC_UNIT_TEMPORAL_HISTORY) uniform sampler2D historyFrames;
#endif

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    SlcSurface centre = slcDecodeSurfaceRecord(texelFetch(guide, pixel, 0));
    if (!centre.valid) {
        imageStore(outFiltered, pixel, vec4(0.0, 0.0, 0.0, 1.0));
#if SLC_FILTER_SPLIT && SLC_FILTER_AXIS == 0
        imageStore(outGlossyFiltered, pixel, vec4(0.0, 0.0, 0.0, 1.0));
#endif
        return;
    }
    mat4 view = slcFrame.view;
    int radius = slcFrame.filterRadius;
    float depthSigma = slcFrame.filterDepthSigma;
    float depth = -(view * vec4(centre.position, 1.0)).z;
#if SLC_FILTER_PLANE
    float planeScale = 1.0 / (SLC_FILTER_PLANE_SIGMA * slcPixelFootprint(centre.position));
#endif
    ivec2 step = SLC_FILTER_AXIS == 0 ? ivec2(1, 0) : ivec2(0, 1);
    float sigmaSpatial = max(0.5 * float(radius), 1.0);
#if SLC_FILTER_TEMPORAL
    float frames = texelFetch(historyFrames, pixel, 0).a;
    float full = slcFrame.temporalFilterFull;
    if (frames > full) sigmaSpatial *= pow(frames / full, -SLC_TEMPORAL_FILTER_FALLOFF);
#endif
    vec3 sum = vec3(0.0);
    float weights = 0.0;
#if SLC_FILTER_SPLIT
    int glossyRadius = slcFrame.glossyFilterRadius;
    float sigmaGlossy = max(0.5 * float(glossyRadius), 1.0);
#if SLC_FILTER_TEMPORAL
    float glossyFrames = texelFetch(glossyHistoryFrames, pixel, 0).a;
    float glossyFull = slcFrame.glossyTemporalFilterFull;
    if (glossyFrames > glossyFull) sigmaGlossy *= pow(glossyFrames / glossyFull, -SLC_TEMPORAL_FILTER_FALLOFF);
#endif
    vec3 glossySum = vec3(0.0);
    float glossyWeights = 0.0;
#endif
    for (int i = -radius; i <= radius; ++i) {
        ivec2 q = pixel + step * i;
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, slcSize))) continue;
        SlcSurface s = slcDecodeSurfaceRecord(texelFetch(guide, q, 0));
        if (!s.valid) continue;
#if SLC_FILTER_PLANE
        float dz = dot(centre.normal, s.position - centre.position) * planeScale;
#else
        float d = -(view * vec4(s.position, 1.0)).z;
        float dz = (d - depth) / (depthSigma * depth);
#endif
        float edge = exp(-dz * dz) * slcFilterNormalWeight(dot(centre.normal, s.normal));
        float w = exp(-0.5 * float(i * i) / (sigmaSpatial * sigmaSpatial)) * edge;
        sum += w * texelFetch(inIrradiance, q, 0).rgb;
        weights += w;
#if SLC_FILTER_SPLIT
        if (abs(i) <= glossyRadius) {
            float g = exp(-0.5 * float(i * i) / (sigmaGlossy * sigmaGlossy)) * edge;
            glossySum += g * texelFetch(inGlossyPart, q, 0).rgb;
            glossyWeights += g;
        }
#endif
    }
    vec3 filtered = weights > 0.0 ? sum / weights : vec3(0.0);
#if SLC_FILTER_SPLIT
    vec3 glossyFiltered = glossyWeights > 0.0 ? glossySum / glossyWeights : vec3(0.0);
#if SLC_FILTER_AXIS == 0
    imageStore(outGlossyFiltered, pixel, vec4(glossyFiltered, 1.0));
#else
    filtered += glossyFiltered;
#endif
#endif
    imageStore(outFiltered, pixel, vec4(filtered, 1.0));
}
