// Proxy meshes of the raster methods (`splat`, `clustered`): one instance per VPL of the class being drawn,
// the unit-sphere proxy mesh (scaled by 1/inradius so its faces enclose the unit sphere) mapped onto the
// VPL's bound. A spheroid is the affine image C + A⁻¹·v of the unit sphere, and an affine map keeps
// "the mesh encloses the sphere", so the mapped mesh encloses the spheroid (spec §5.2).
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"

layout(location = 0) in vec3 inPosition;   // a proxy-mesh vertex, already scaled to enclose the unit sphere

uniform mat4 view;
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
    vec3 p = inPosition * (1.0 + SLC_BOUND_MARGIN);
    vec3 world;
    if (uint(v.positionKind.w) != SLC_KIND_GLOSSY || bound == SLC_BOUND_TIGHT_SPHERE) {
        world = vec3(v.centerExtent) + v.centerExtent.w * p;
    } else if (bound == SLC_BOUND_SPHERE) {
        world = vec3(v.positionKind) + (v.fluxRange.w / v.albedoAlpha.w) * p;
    } else {
        vec3 w = vec3(v.axisB);
        float a = v.centerExtent.w, b = v.axisB.w;
        world = vec3(v.centerExtent) + b * p + (a - b) * dot(w, p) * w;
    }
    vec4 viewSpace = view * vec4(world, 1.0);
    viewPosition = viewSpace.xyz;
    gl_Position = classProj * viewSpace;
}
