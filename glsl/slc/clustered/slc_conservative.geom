// Conservative rasterization at cluster-grid resolution for `clustered`, and the hand-off of each whole
// proxy triangle to the fragment stage (which clips it to its tile for the exact depth range).
//   SLC_CONSERVATIVE_GS 1: emulation, Hasselgren et al. (GPU Gems 2 ch. 42) algorithm 2: in homogeneous
//     clip space (x, y, w) each edge is a plane through the origin; push each outward by the pixel
//     semi-diagonal, intersect adjacent pushed edges for the new vertices, and pass the triangle's NDC AABB
//     (grown by half a pixel) so the fragment stage discards the acute-corner overshoot.
//   SLC_CONSERVATIVE_GS 0: the driver rasterizes conservatively (GL_NV_conservative_raster or
//     GL_INTEL_conservative_rasterization); the triangle passes unchanged.
// Slivers become their grown AABB (see below).
// Triangles with a vertex at w ≤ 0 (crossing the eye plane) have no meaningful screen footprint: they
// become a full-grid quad, and the fragment stage's clipping decides every tile exactly.
#ifndef SLC_CONSERVATIVE_GS
#define SLC_CONSERVATIVE_GS 1
#endif

layout(triangles) in;
layout(triangle_strip, max_vertices = 4) out;

#include "common/slc_shared.glsl"
#include "slc/raster/slc_raster_layout.glsl"
#include "slc/slc_frame.glsl"

flat in uint vplIndex[];
in vec3 viewPosition[];

flat out uint triangleVpl;
flat out vec3 triangleView[3];
flat out vec4 triangleBox;     // NDC AABB (min.xy, max.xy) grown by half a cell
flat out uint triangleFront;   // faces the eye

// The largest |component| of three vectors, at least `floor`: dividing by it keeps squares and cross
// products of bounds up to 1e14 units (r/α at the range clamp) far from float overflow.
float largest(vec3 a, vec3 b, vec3 c, float floor) {
    vec3 m = max(abs(a), max(abs(b), abs(c)));
    return max(max(m.x, m.y), max(m.z, floor));
}

void emitCommon() {
    triangleVpl = vplIndex[0];
    for (int i = 0; i < 3; ++i) triangleView[i] = viewPosition[i];
    // Orientation in scaled coordinates (a positive scale keeps its sign): unscaled, the triple product of
    // a 1e14-unit proxy is ~1e42, overflows, and turned front faces into back faces.
    float s = 1.0 / largest(viewPosition[0], viewPosition[1], viewPosition[2], 1e-30);
    vec3 v0 = viewPosition[0] * s, v1 = viewPosition[1] * s, v2 = viewPosition[2] * s;
    triangleFront = dot(cross(v1 - v0, v2 - v0), -v0) > 0.0 ? 1u : 0u;
}

void main() {
    vec2 halfPixel = slcFrame.clusterHalfCell;
    vec4 c[3] = vec4[3](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position);
    if (min(c[0].w, min(c[1].w, c[2].w)) <= 1e-6) {
        const vec2 corners[4] = vec2[4](vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(1, 1));
        for (int i = 0; i < 4; ++i) {
            emitCommon();
            triangleBox = vec4(-2.0, -2.0, 2.0, 2.0);
            gl_Position = vec4(corners[i], 0.0, 1.0);
            EmitVertex();
        }
        EndPrimitive();
        return;
    }
    vec2 ndc[3] = vec2[3](c[0].xy / c[0].w, c[1].xy / c[1].w, c[2].xy / c[2].w);
    // The box only discards cells and bounds the sliver quad: clamped to the grid's [-1, 1] and a margin it
    // discards the same cells, and the quad stays small enough to rasterize exactly.
    vec4 box = clamp(vec4(min(ndc[0], min(ndc[1], ndc[2])) - halfPixel, max(ndc[0], max(ndc[1], ndc[2])) + halfPixel),
                     vec4(-2.0), vec4(2.0));
    // Past SLC_PROXY_MAX_NDC float clipping of the triangle loses cells: rasterize the whole grid (within
    // the box) and let the fragment stage clip the triangle exactly per tile.
    float reach = max(max(max(abs(ndc[0].x), abs(ndc[0].y)), max(abs(ndc[1].x), abs(ndc[1].y))),
                      max(abs(ndc[2].x), abs(ndc[2].y)));
    if (!(reach <= SLC_PROXY_MAX_NDC)) {
        const vec2 corners[4] = vec2[4](vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(1, 1));
        for (int i = 0; i < 4; ++i) {
            emitCommon();
            triangleBox = box;
            gl_Position = vec4(corners[i], 0.0, 1.0);
            EmitVertex();
        }
        EndPrimitive();
        return;
    }
#if SLC_CONSERVATIVE_GS
    // Slivers (thinner than 1 % of a cell): the sign of their area is not reliable in float, so the pushed
    // edges could move inwards. Their grown AABB is conservative and the fragment stage clips exactly.
    // In NDC scaled by its largest coordinate k ≥ 1 (off-screen vertices reach 1e28): area·k² < 0.01·h·length·k.
    float k = largest(vec3(ndc[0], 0.0), vec3(ndc[1], 0.0), vec3(ndc[2], 0.0), 1.0);
    vec2 e01 = (ndc[1] - ndc[0]) / k, e02 = (ndc[2] - ndc[0]) / k, e12 = (ndc[2] - ndc[1]) / k;
    float longest = sqrt(max(dot(e01, e01), max(dot(e02, e02), dot(e12, e12))));
    float twiceArea = abs(e01.x * e02.y - e01.y * e02.x);
    if (twiceArea * k < 0.01 * min(halfPixel.x, halfPixel.y) * longest) {
        const vec2 corners[4] = vec2[4](vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 1));
        for (int i = 0; i < 4; ++i) {
            emitCommon();
            triangleBox = box;
            gl_Position = vec4(mix(box.xy, box.zw, corners[i]), 0.0, 1.0);
            EmitVertex();
        }
        EndPrimitive();
        return;
    }
    // Homogeneous (x, y, w) scaled per vertex to at most 1 (w > 0, so the projected triangle is the same):
    // the edge planes and their intersections then stay far from float overflow.
    vec3 p[3];
    for (int i = 0; i < 3; ++i) p[i] = c[i].xyw / largest(c[i].xyw, c[i].xyw, c[i].xyw, 1e-30);
    vec3 e[3];
    for (int i = 0; i < 3; ++i) e[i] = cross(p[i], p[(i + 1) % 3]);
    // Orient the edge planes so that the triangle is on their positive side.
    if (dot(e[0], p[2]) < 0.0) for (int i = 0; i < 3; ++i) e[i] = -e[i];
    if (dot(e[0], p[2]) == 0.0) return;  // degenerate: no area (its neighbours cover its edges)
    // Pushed 1 % further than the semi-diagonal: intersecting the pushed edges costs float precision, and
    // ConservativeGLTest saw cells reached to 3e-4 of their width missed without the margin.
    for (int i = 0; i < 3; ++i) e[i].z += 1.01 * dot(halfPixel, abs(e[i].xy));
    for (int i = 0; i < 3; ++i) {
        vec3 v = cross(e[(i + 2) % 3], e[i]);   // the pushed edges meeting at vertex i
        if (v.z < 0.0) v = -v;
        emitCommon();
        triangleBox = box;
        gl_Position = vec4(v.x, v.y, 0.0, v.z);
        EmitVertex();
    }
#else
    for (int i = 0; i < 3; ++i) {
        emitCommon();
        triangleBox = box;
        gl_Position = vec4(c[i].xy, 0.0, c[i].w);
        EmitVertex();
    }
#endif
    EndPrimitive();
}
