// Proxy meshes of the raster methods (`splat`, `clustered`): one instance per VPL of the class being drawn,
// the unit-sphere proxy mesh (scaled by 1/inradius so its faces enclose the unit sphere) mapped onto the
// VPL's bound by slcProxyVertex (common/slc_shared.glsl), so the mapped mesh encloses the bound.
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"

layout(location = SLC_LOCATION_PROXY_POSITION) in vec3 inPosition;   // a proxy-mesh vertex, already scaled to enclose the unit sphere

uniform mat4 classProj;    // projection with the class's sub-pixel offset onto its sub-image (or cluster grid)
uniform uint vplBase;      // first VPL of this draw in the VPL buffer
uniform int bound;         // SLC_BOUND_*
uniform uint classIndex;   // the class drawn: instances at or beyond its live count collapse to nothing
uniform uint kind;
uniform uint chunkStart;   // class-local index of instance 0

flat out uint vplIndex;    // relative to vplBase
out vec3 viewPosition;

void main() {
    vplIndex = uint(gl_InstanceID);
    SlcClassRange range = classRanges[classIndex];
    uint live = kind == SLC_KIND_GLOSSY ? range.liveGlossy : range.liveDiffuse;
    if (chunkStart + uint(gl_InstanceID) >= live) {
        // Zero-area triangles: no fragment, and the conservative stage drops them as degenerate.
        viewPosition = vec3(0.0, 0.0, -1.0);
        gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    SlcVpl v = vpls[vplBase + uint(gl_InstanceID)];
    vec3 world = slcProxyVertex(v, bound, inPosition);
    vec4 viewSpace = slcFrame.view * vec4(world, 1.0);
    viewPosition = viewSpace.xyz;
    gl_Position = classProj * viewSpace;
}
