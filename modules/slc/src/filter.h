// The cross-bilateral filter of E (interleaved sampling's reconstruction), two separable passes guided by
// the host's G-buffer through slcDecodeSurface:
//
//   G-buffer ─► slc_filter_guide.comp (once a frame) ─► guide RGBA32UI (each pixel's surface, owned)
//   E ─► slc_filter.comp (x) ─► temporary RGBA32F (owned, resized with the frame) ─► slc_filter.comp (y) ─► E
//
// The taps read the guide (one texel: the surface's position and normal, slcEncodeSurfaceRecord) instead of
// decoding the host's G-buffer: at 1920 × 1080 and radius 8 that is 68 decodes a pixel for E and L_s.
//
// With split kinds (outputs.h), the same passes filter the glossy VPLs' part at radius max(K_g,
// SLC_FILTER_MIN_RADIUS) from the same edge weights (programs built with SLC_FILTER_SPLIT), and the y pass
// adds it to E:
//
//   E, glossy part ─► (x) ─► temporary, glossy temporary ─► (y) ─► E = filtered E + filtered glossy part
//
// Radius, depth and normal weights come from the frame block (SLC_FILTER_* of the shared header). An
// accumulated output (Settings::temporal) is filtered with a spatial σ that narrows with its history's n.
#pragma once

#include "technique.h"

namespace slc::detail {

class Filter {
public:
    // The guide's program first: the context compiles the host's surface decode in it.
    static std::vector<ProgramDesc> programs();
    // The filter's members of the frame block: radius max(K, SLC_FILTER_MIN_RADIUS), the glossy part's
    // max(K_g, SLC_FILTER_MIN_RADIUS), and the edge weights.
    static void fillUniforms(shared::SlcFrameUniforms& u, const Settings& s);
    // The frame's guide, once before the outputs are filtered.
    void prepare(FrameContext& frame);
    // `history`: the output's temporal history (its n narrows the filter), or 0 for the plain filter.
    // `glossyPart` (split kinds): the output's glossy VPLs' part, filtered at its own radius and added;
    // `glossyHistory` its history, as `history`.
    void run(FrameContext& frame, GLuint irradiance, GLuint history = 0, GLuint glossyPart = 0,
             GLuint glossyHistory = 0);

private:
    gl::Texture mGuide;
    gl::Texture mTemporary, mGlossyTemporary;  // the second with split kinds only
};

}  // namespace slc::detail
