// The module's view of a G-buffer pixel. The host supplies slcDecodeSurface (ContextDesc::surfaceDecodeGlsl),
// which the library stores as "slc/host_surface_decode.glsl" and includes here.
#ifndef SLC_SURFACE_GLSL
#define SLC_SURFACE_GLSL
#include "slc/slc_frame.glsl"

struct SlcSurface {
    bool valid;       // false for background pixels
    vec3 position;    // world space
    vec3 normal;      // world space, unit
    // The receiver's specular lobe, read only with Settings::glossyReceivers: GGX with α = roughness²
    // (perceptual roughness in [0, 1], clamped as the VPLs' is) and Schlick F0 (linear RGB in [0, 1];
    // slcF0 gives glTF's from base colour, metallic and the specular factor).
    float roughness;
    vec3 f0;
};

// The host's G-buffer textures (FrameInputs::gbuffer, FrameInputs::depth), bound to these units.
layout(binding = SLC_UNIT_GBUFFER0 + 0) uniform sampler2D slcGbuffer0;
layout(binding = SLC_UNIT_GBUFFER0 + 1) uniform sampler2D slcGbuffer1;
layout(binding = SLC_UNIT_GBUFFER0 + 2) uniform sampler2D slcGbuffer2;
layout(binding = SLC_UNIT_GBUFFER0 + 3) uniform sampler2D slcGbuffer3;
layout(binding = SLC_UNIT_DEPTH) uniform sampler2D slcDepth;

// The surface a decode function starts from: background, every field defined.
SlcSurface slcDefaultSurface() {
    SlcSurface s;
    s.valid = false;
    s.position = vec3(0.0);
    s.normal = vec3(0.0, 0.0, 1.0);
    s.roughness = 1.0;
    s.f0 = vec3(0.0);
    return s;
}

// A surface's position and normal as one RGBA32UI texel (the filter's guide, temporal accumulation's
// receiver records): xyz = floatBitsToUint(position), w = packSnorm2x16(slcOctEncode(normal)), or
// w = SLC_TEMPORAL_NO_SURFACE for a pixel without a surface. The position is exact, the normal within
// about 3e-5 rad.
uvec4 slcEncodeSurfaceRecord(SlcSurface s) {
    if (!s.valid) return uvec4(0u, 0u, 0u, SLC_TEMPORAL_NO_SURFACE);
    return uvec4(floatBitsToUint(s.position), packSnorm2x16(slcOctEncode(s.normal)));
}
SlcSurface slcDecodeSurfaceRecord(uvec4 record) {
    SlcSurface s = slcDefaultSurface();
    if (record.w == SLC_TEMPORAL_NO_SURFACE) return s;
    s.valid = true;
    s.position = uintBitsToFloat(record.xyz);
    s.normal = slcOctDecode(unpackSnorm2x16(record.w));
    return s;
}

// World position of a pixel centre from a [0, 1] window depth. `precise` so that every method reconstructs
// bit-identical receivers, whichever shader the function is inlined into.
vec3 slcReconstructPosition(ivec2 pixel, float depth) {
    precise vec2 ndc = (vec2(pixel) + 0.5) / vec2(slcSize) * 2.0 - 1.0;
    precise vec4 world = slcFrame.inverseViewProj * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    precise vec3 position = world.xyz / world.w;
    return position;
}

// The same for a host under glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), where NDC z is the window depth
// (reversed Z or not: the matrices say which).
vec3 slcReconstructPositionZeroToOne(ivec2 pixel, float depth) {
    precise vec2 ndc = (vec2(pixel) + 0.5) / vec2(slcSize) * 2.0 - 1.0;
    precise vec4 world = slcFrame.inverseViewProj * vec4(ndc, depth, 1.0);
    precise vec3 position = world.xyz / world.w;
    return position;
}

// World size of one pixel at a receiver: the distance to the point one pixel to its right at the same
// window depth (this frame's projection; perspective or orthographic alike). The filter's plane weight and
// temporal accumulation's receiver test measure distances in it.
float slcPixelFootprint(vec3 position) {
    vec4 clip = slcFrame.viewProj * vec4(position, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec4 right = slcFrame.inverseViewProj * vec4(ndc.x + 2.0 / float(slcSize.x), ndc.y, ndc.z, 1.0);
    return distance(right.xyz / right.w, position);
}

#include "slc/host_surface_decode.glsl"

#endif
