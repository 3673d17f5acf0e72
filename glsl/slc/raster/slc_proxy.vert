// Proxy meshes of the raster methods (`splat`, `clustered`): one instance per VPL of the class being drawn,
// the unit-sphere proxy mesh (scaled by 1/inradius so its faces enclose the unit sphere) mapped onto the
// VPL's bound by slcProxyVertex (slc_raster_layout.glsl), so the mapped mesh encloses the bound.
#include "common/slc_shared.glsl"
#include "slc/raster/slc_raster_layout.glsl"
#define SLC_USES_VPLS
#define SLC_USES_CLASS_RANGES
#include "slc/slc_buffers.glsl"

#ifndef SLC_SCREEN_QUAD
#define SLC_SCREEN_QUAD 0
#endif

// A proxy-mesh vertex, already scaled to enclose the unit sphere (w = 0), or a corner of the screen quad
// (w = 1, xy = NDC corner), drawn only with SLC_SCREEN_QUAD (splat).
layout(location = SLC_LOCATION_PROXY_POSITION) in vec4 inPosition;

uniform mat4 classProj;    // projection with the class's sub-pixel offset onto its sub-image (or cluster grid)
uniform uint vplBase;      // first VPL of this draw in its kind's VPL buffer
uniform int bound;         // SLC_BOUND_*
uniform uint classIndex;   // the class drawn: instances at or beyond its live count collapse to nothing
uniform uint kind;
uniform uint chunkStart;   // class-local index of instance 0

#if SLC_SCREEN_QUAD
uniform float proxyRadius; // the proxy mesh's circumradius (its vertices' distance from the centre)
flat out uint screenQuad;  // 1: this VPL is drawn as a screen quad, the fragment tests the bound exactly
#endif

flat out uint vplIndex;    // relative to vplBase
out vec3 viewPosition;

void collapse() {          // zero-area triangles: no fragment, and the conservative stage drops them
    viewPosition = vec3(0.0, 0.0, -1.0);
    gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}

void main() {
    vplIndex = uint(gl_InstanceID);
    SlcClassRange range = classRanges[classIndex];
    uint live = range.live[kind];
    if (chunkStart + uint(gl_InstanceID) >= live) {
        collapse();
        return;
    }
    SlcVpl v = slcLoadVpl(kind, vplBase + uint(gl_InstanceID));
#if SLC_SCREEN_QUAD
    // Either the proxy or the quad of each VPL: the same decision at every vertex of the instance.
    screenQuad = slcProxyNeedsScreenQuad(v, bound, slcFrame.view, classProj, proxyRadius) ? 1u : 0u;
    if ((inPosition.w != 0.0) != (screenQuad != 0u)) {
        collapse();
        return;
    }
    if (screenQuad != 0u) {
        viewPosition = vec3(0.0, 0.0, -1.0);
        gl_Position = vec4(inPosition.xy, 0.0, 1.0);
        return;
    }
#endif
    vec3 world = slcProxyVertex(v, bound, inPosition.xyz, slcViewRoundingSlack(vec3(v.centerExtent), slcFrame.view));
    vec4 viewSpace = slcFrame.view * vec4(world, 1.0);
    viewPosition = viewSpace.xyz;
    gl_Position = classProj * viewSpace;
}
