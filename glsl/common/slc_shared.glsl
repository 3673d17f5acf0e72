// SLC shared header: everything every pass and the C++ side share, in dependency order: the ABI, the
// shared layouts, the BRDF, the bounds, the estimator and visibility's tests (common/slc_*.glsl). Each method's own layouts
// live beside its shaders (slc/tiled/, slc/clustered/, slc/raster/).
//
// This file is valid GLSL 4.50 and valid C++17 at once: C++ includes it through <slc/shared.h>, which
// defines SLC_FN as `inline`, `precise` as nothing and brings glm's vector types and functions into scope.
// Every pass of every method and every CPU test uses these definitions, so they cannot drift apart.
// Rules that keep it valid in both languages: float literals carry `f`, no swizzles (vec3(v) instead of
// v.xyz), no out-parameters (return structs), no overloading on vector size.
//
// Notation follows docs/derivations.md: a VPL sits at x_v with normal n and unit ω_i towards the
// light, flux Φ; ω_o is the unit direction from the VPL to a receiver x at distance l; δ is the roulette
// threshold and ξ ∈ (0, 1] the VPL's random number; α = roughness², clamped to [SLC_ALPHA_MIN, 1].
#ifndef SLC_SHARED_GLSL
#define SLC_SHARED_GLSL

#include "common/slc_abi.glsl"
#include "common/slc_layouts.glsl"
#include "common/slc_brdf.glsl"
#include "common/slc_bounds.glsl"
#include "common/slc_record.glsl"
#include "common/slc_estimator.glsl"
#include "common/slc_visibility.glsl"

#endif  // SLC_SHARED_GLSL
