// The GPU record (shared header layout) of a dumped VPL, for CPU re-evaluation in tests.
#pragma once

#include <slc/shared.h>
#include <slc/slc.h>

namespace slctest {

inline slc::shared::SlcVpl toRecord(const slc::Vpl& v) {
    using namespace slc::shared;
    SlcVpl r{};
    r.positionKind = vec4(v.position, float(v.glossy ? SLC_KIND_GLOSSY : SLC_KIND_DIFFUSE));
    r.normalSite = vec4(v.normal, float(v.site));
    r.wiXi = vec4(v.wi, v.xi);
    r.fluxRange = vec4(v.flux, v.range);
    r.albedoAlpha = vec4(v.albedo, v.alpha);
    r.f0 = vec4(v.f0, 1.0f);
    r.centerExtent = vec4(v.center, v.glossy ? v.a : v.radius);
    r.axisB = vec4(v.glossy ? v.axis : v.normal, v.b);
    return r;
}

}  // namespace slctest
