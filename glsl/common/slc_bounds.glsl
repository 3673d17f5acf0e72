// Random ranges and the bounds that hold them (docs/derivations.md §1): the glossy spheroid, the diffuse
// sphere, a VPL's bound by SLC_BOUND_* mode and the per-pixel test against it, the rounding slack of
// the view transform and a bound grown by it.
// Valid GLSL 4.50 and valid C++17 at once (see common/slc_shared.glsl for the rules); C++ reads it through
// <slc/shared.h>.
#ifndef SLC_BOUNDS_GLSL
#define SLC_BOUNDS_GLSL

#include "common/slc_brdf.glsl"

// The diffuse VPL's tight sphere around its range lobe l_max = R·sqrt(cos θ_o) (docs/derivations.md §1.1, go-beyond (a)):
// centre x_v + 3^(-3/4)·R·n, radius sqrt(2)·3^(-3/4)·R, 0.239 times the volume of the sphere of radius R.
const float SLC_DIFFUSE_CENTER_OFFSET = 0.438691337650831f;
const float SLC_DIFFUSE_RADIUS_SCALE = 0.620403239401928f;

// ---- random ranges (docs/derivations.md §1.1–§1.4) ----
// Glossy: r = sqrt(max_c(Φ F_max)_c / (2π δ ξ (|cos θ_i| + sqrt(α² + (1−α²) cos²θ_i)))), so that
// l_max(ω_o) ≤ s(ω_o) = r·sqrt(π D(cos(θ/2))). Written as sqrt(peak)·inversesqrt(·) so no square overflows.
SLC_FN float slcGlossyRange(vec3 flux, vec3 f0, float cosI, float alpha, float delta, float xi) {
    float peak = slcMax3(flux * slcFresnelMax(f0, cosI));
    if (!(peak > 0.0f) || !(cosI > 0.0f)) return 0.0f;
    float c = cosI;
    float denominator = 2.0f * SLC_PI * delta * xi * (c + sqrt(alpha * alpha + (1.0f - alpha * alpha) * c * c));
    return min(sqrt(peak) * inversesqrt(denominator), SLC_MAX_RANGE);
}
// Diffuse: R = sqrt(max_c(Φ ρ)_c / (π δ ξ)), and l_max(ω_o) = R·sqrt(cos θ_o).
SLC_FN float slcDiffuseRange(vec3 flux, vec3 albedo, float delta, float xi) {
    float peak = slcMax3(flux * albedo);
    if (!(peak > 0.0f)) return 0.0f;
    return min(sqrt(peak) * inversesqrt(SLC_PI * delta * xi), SLC_MAX_RANGE);
}

// ---- bounding volumes ----
SLC_FN vec3 slcMirror(vec3 n, vec3 wi) { return normalize(2.0f * dot(wi, n) * n - wi); }

// The GGX spheroid (docs/derivations.md §1.3): prolate, axis ω_r, semi-axes a = r(1+α²)/(2α) along it and b = r across,
// centre x_v + c·ω_r with c = r(1−α²)/(2α); the VPL is a focus. Reaches r/α forward and r·α backward.
struct SlcSpheroid {
    vec3 center;
    vec3 axis;
    float a;
    float b;
};
SLC_FN SlcSpheroid slcGlossySpheroid(vec3 position, vec3 n, vec3 wi, float alpha, float r) {
    SlcSpheroid s;
    s.axis = slcMirror(n, wi);
    s.a = r * (1.0f + alpha * alpha) / (2.0f * alpha);
    s.b = r;
    s.center = position + s.axis * (r * (1.0f - alpha * alpha) / (2.0f * alpha));
    return s;
}

struct SlcSphere {
    vec3 center;
    float radius;
};
SLC_FN SlcSphere slcDiffuseSphere(vec3 position, vec3 n, float bigR) {
    SlcSphere s;
    s.center = position + n * (SLC_DIFFUSE_CENTER_OFFSET * bigR);
    s.radius = SLC_DIFFUSE_RADIUS_SCALE * bigR;
    return s;
}

// Fills the bound of a VPL from its position, normal, ω_i, α and range.
SLC_FN SlcVpl slcWithBound(SlcVpl v) {
    vec3 x = vec3(v.positionKind);
    vec3 n = vec3(v.normalSite);
    float range = v.fluxRange.w;
    if (uint(v.positionKind.w) == SLC_KIND_GLOSSY) {
        SlcSpheroid e = slcGlossySpheroid(x, n, vec3(v.wiXi), v.albedoAlpha.w, range);
        v.centerExtent = vec4(e.center, e.a);
        v.axisB = vec4(e.axis, e.b);
    } else {
        SlcSphere s = slcDiffuseSphere(x, n, range);
        v.centerExtent = vec4(s.center, s.radius);
        v.axisB = vec4(n, 0.0f);
    }
    return v;
}

// Fills ξ, the range and the bound of a VPL whose position, normal, ω_i, Φ, ρ, F0, α and kind are set.
SLC_FN SlcVpl slcAssignRange(SlcVpl v, float delta, float xi) {
    vec3 n = vec3(v.normalSite);
    vec3 flux = vec3(v.fluxRange);
    v.wiXi.w = xi;
    float range = uint(v.positionKind.w) == SLC_KIND_GLOSSY
                      ? slcGlossyRange(flux, vec3(v.f0), dot(n, vec3(v.wiXi)), v.albedoAlpha.w, delta, xi)
                      : slcDiffuseRange(flux, vec3(v.albedoAlpha), delta, xi);
    v.fluxRange.w = range;
    v.f0.w = range > 0.0f ? 1.0f : 0.0f;
    return slcWithBound(v);
}

// ---- bounds at a receiver ----
// Bounds are inflated by this relative margin before the tests, so that float rounding between a bound and
// the exact roulette test (l_max/s reaches 0.99995 in BoundsTest) can never drop a contributing VPL.
const float SLC_BOUND_MARGIN = 1.0e-3f;
const int SLC_BOUND_ELLIPSOID = 0;
const int SLC_BOUND_SPHERE = 1;
const int SLC_BOUND_TIGHT_SPHERE = 2;

// The bound a method tests for a VPL, by SLC_BOUND_* mode, before margin and slack: the glossy spheroid
// (ellipsoid), the sphere around it (tight sphere: its centre, radius a), the sphere at the VPL of radius
// r/α (sphere); a diffuse VPL's sphere in every mode. A sphere has b = a and the axis (0, 0, 1).
SLC_FN SlcSpheroid slcTestedBound(SlcVpl v, int bound) {
    bool glossy = uint(v.positionKind.w) == SLC_KIND_GLOSSY;
    bool centred = glossy && bound == SLC_BOUND_SPHERE, stretched = glossy && bound == SLC_BOUND_ELLIPSOID;
    SlcSpheroid e;
    e.center = centred ? vec3(v.positionKind) : vec3(v.centerExtent);
    e.a = centred ? v.fluxRange.w / v.albedoAlpha.w : v.centerExtent.w;
    e.b = stretched ? v.axisB.w : e.a;
    e.axis = stretched ? vec3(v.axisB) : vec3(0.0f, 0.0f, 1.0f);
    return e;
}

// Whether the point at d = x − x_v from the VPL lies in its bound (inflated by SLC_BOUND_MARGIN), by
// SLC_BOUND_* mode (diffuse VPLs: their sphere): the exact test `splat` uses where it draws a screen quad
// instead of the proxy, and the per-pixel test of slcEvaluateVpl. Computed from d, as slcEvaluateVpl computes
// it, and the centre's offset from the VPL, never from the stored world-space centre, whose absolute
// rounding (an ulp of |C|) the relative margin could not cover far from the origin.
SLC_FN bool slcInsideBoundAt(SlcVpl v, int bound, vec3 d) {
    float m = 1.0f + SLC_BOUND_MARGIN;
    float range = v.fluxRange.w;
    if (uint(v.positionKind.w) != SLC_KIND_GLOSSY) {
        vec3 q = d - vec3(v.normalSite) * (SLC_DIFFUSE_CENTER_OFFSET * range);
        return dot(q, q) <= v.centerExtent.w * v.centerExtent.w * m * m;
    }
    float alpha = v.albedoAlpha.w;
    if (bound == SLC_BOUND_SPHERE) {
        float radius = range / alpha;
        return dot(d, d) <= radius * radius * m * m;
    }
    vec3 axis = vec3(v.axisB);
    vec3 q = d - axis * (range * (1.0f - alpha * alpha) / (2.0f * alpha));
    if (bound == SLC_BOUND_TIGHT_SPHERE) return dot(q, q) <= v.centerExtent.w * v.centerExtent.w * m * m;
    float along = dot(q, axis) / v.centerExtent.w;
    vec3 across = (q - dot(q, axis) * axis) / v.axisB.w;
    return along * along + dot(across, across) <= m * m;
}

SLC_FN bool slcInsideBound(SlcVpl v, int bound, vec3 x) {
    precise vec3 d = x - vec3(v.positionKind);
    return slcInsideBoundAt(v, bound, d);
}

// The absolute rounding of taking a world point near c into view space (and of the receivers near it):
// a few ulps of the coordinates and of the view's translation (2^-20 = 16 float ulps of their sums). The
// relative SLC_BOUND_MARGIN cannot cover it far from the origin: at 10^4 units an ulp is ~1e-3, more than
// the margin of a 0.1-unit bound. Raster proxies, their depth tests and the tile tests add it.
SLC_FN float slcViewRoundingSlack(vec3 c, mat4 view) {
    vec3 t = vec3(view[3]);
    return (abs(c.x) + abs(c.y) + abs(c.z) + abs(t.x) + abs(t.y) + abs(t.z)) * (1.0f / 1048576.0f);
}

// A bound grown to hold every point within `slack` of it (the rounding of taking points into view space):
// the spheroid (semi-axes a along its axis, b ≤ a across) scaled about its centre by 1 + slack/b, whose
// support h(ν) ≥ b grows by slack·h/b ≥ slack in every direction. Adding slack to each semi-axis would not
// do: across a needle's axis at an angle its support grows by only 2·sqrt(ab)/(a + b)·slack (0.28·slack at
// a = 50b, α = 0.01). Returns (a', b'); a sphere (a = b) grows by slack and stays a sphere.
SLC_FN vec2 slcGrownSemiAxes(float a, float b, float slack) {
    if (!(a > b && b > 0.0f)) return vec2(max(a, b) + slack);
    return vec2(a + a * (slack / b), b + slack);
}

#endif  // SLC_BOUNDS_GLSL
