// What temporal accumulation keeps of a receiver from one frame to the next, and how a history sample is
// recognised as the same receiver (docs/temporal.md):
//
//   receiver record  rgba32ui  slcEncodeSurfaceRecord (slc_surface.glsl): world position bits and octahedral
//                               normal, or w = SLC_TEMPORAL_NO_SURFACE for a pixel without a surface
#ifndef SLC_TEMPORAL_GLSL
#define SLC_TEMPORAL_GLSL
#include "slc/slc_surface.glsl"

uvec4 slcEncodeHistorySurface(SlcSurface s) { return slcEncodeSurfaceRecord(s); }

// Whether a record of the last frame is this frame's receiver: a surface whose position lies within
// SLC_TEMPORAL_PLANE_TOLERANCE footprints of the receiver's tangent plane (a plane distance, so that
// neighbours on a grazing floor pass and a wall behind the torus does not) with a normal within
// acos(SLC_TEMPORAL_NORMAL_COS).
bool slcSameReceiver(uvec4 record, SlcSurface s, float footprint) {
    if (record.w == SLC_TEMPORAL_NO_SURFACE) return false;
    SlcSurface r = slcDecodeSurfaceRecord(record);
    vec3 position = r.position, normal = r.normal;
    return abs(dot(s.normal, position - s.position)) <= SLC_TEMPORAL_PLANE_TOLERANCE * footprint &&
           dot(normal, s.normal) >= SLC_TEMPORAL_NORMAL_COS;
}

// The luminance the gradient test compares (Rec. 709 weights).
float slcLuminance(vec3 rgb) { return dot(rgb, vec3(0.2126, 0.7152, 0.0722)); }

#endif
