// The raster methods' proxies (`splat`, `clustered`): a VPL's bound as a mapped mesh, and when a screen
// quad replaces it.
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_RASTER_LAYOUT_GLSL
#define SLC_RASTER_LAYOUT_GLSL

#include "common/slc_shared.glsl"

// The raster methods' proxy vertex: a vertex p of the proxy mesh (which encloses the unit sphere) mapped
// onto the VPL's bound by the bound's affine map, inflated by SLC_BOUND_MARGIN. A spheroid is the affine
// image C + A⁻¹·p of the unit sphere, and an affine map keeps "the mesh encloses the sphere" (docs/derivations.md §5.2).
// slack: the bound is grown by it (slcGrownSemiAxes; slcViewRoundingSlack of the bound's centre).
SLC_FN vec3 slcProxyVertex(SlcVpl v, int bound, vec3 unitProxyVertex, float slack) {
    vec3 p = unitProxyVertex * (1.0f + SLC_BOUND_MARGIN);
    SlcSpheroid e = slcTestedBound(v, bound);
    if (uint(v.positionKind.w) != SLC_KIND_GLOSSY || bound != SLC_BOUND_ELLIPSOID) return e.center + (e.a + slack) * p;
    vec2 ab = slcGrownSemiAxes(e.a, e.b, slack);
    return e.center + ab.y * p + (ab.x - ab.y) * dot(e.axis, p) * e.axis;
}

// Where a proxy would project past |NDC| = SLC_PROXY_MAX_NDC (or reach the eye plane), float clipping of
// its triangles loses whole pixels (1e8-unit vertices at a 1e-6° field of view): `splat` then draws a screen
// quad for that VPL and tests the receiver against the bound exactly; `clustered` rasterizes the whole
// cluster grid for that triangle and clips it exactly per tile.
const float SLC_PROXY_MAX_NDC = 256.0f;

// Whether the proxy of `v` (the bound's enclosing sphere scaled by proxyRadius, the mesh's circumradius)
// reaches clip coordinates past SLC_PROXY_MAX_NDC times its largest w under clip = classProj · view (per
// clip row the sphere spans row·c ± R·|row.xyz|). That ratio is what float clipping loses precision on: it
// grows with the projection's scale (1e8 at a 1e-6° field of view), not with a proxy merely crossing the
// eye plane, which the rasterizer clips exactly enough and which stays a proxy (a screen quad would make
// every pixel of the sub-image a fragment).
SLC_FN bool slcProxyNeedsScreenQuad(SlcVpl v, int bound, mat4 view, mat4 classProj, float proxyRadius) {
    SlcSpheroid e = slcTestedBound(v, bound);  // its enclosing sphere: centre, radius a
    vec4 c = view * vec4(e.center, 1.0f);
    float r = e.a * (1.0f + SLC_BOUND_MARGIN) * proxyRadius;
    vec4 rowX = vec4(classProj[0][0], classProj[1][0], classProj[2][0], classProj[3][0]);
    vec4 rowY = vec4(classProj[0][1], classProj[1][1], classProj[2][1], classProj[3][1]);
    vec4 rowW = vec4(classProj[0][3], classProj[1][3], classProj[2][3], classProj[3][3]);
    float wMax = abs(dot(rowW, c)) + r * length(vec3(rowW));
    float x = abs(dot(rowX, c)) + r * length(vec3(rowX));
    float y = abs(dot(rowY, c)) + r * length(vec3(rowY));
    return !(max(x, y) <= SLC_PROXY_MAX_NDC * wMax);  // NaN or Inf: the quad, which is always exact
}

#endif  // SLC_RASTER_LAYOUT_GLSL
