// The cross-bilateral filter of E (interleaved sampling's reconstruction), two separable passes guided by
// the host's G-buffer through slcDecodeSurface:
//
//   E ─► slc_filter.comp (x) ─► temporary RGBA32F (owned, resized with the frame) ─► slc_filter.comp (y) ─► E
//
// With split kinds (outputs.h), the glossy VPLs' part follows at radius max(K_g, SLC_FILTER_MIN_RADIUS), its
// y pass adding the filtered part to E (programs built with SLC_FILTER_GLOSSY_PART):
//
//   glossy part ─► (x) ─► temporary ─► (y, adds) ─► E
//
// Radius, depth and normal weights come from the frame block (SLC_FILTER_* of the shared header). An
// accumulated output (Settings::temporal) is filtered with a spatial σ that narrows with its history's n.
#pragma once

#include "technique.h"

namespace slc::detail {

class Filter {
public:
    static std::vector<ProgramDesc> programs();
    // The filter's members of the frame block: radius max(K, SLC_FILTER_MIN_RADIUS), the glossy part's
    // max(K_g, SLC_FILTER_MIN_RADIUS), and the edge weights.
    static void fillUniforms(shared::SlcFrameUniforms& u, const Settings& s);
    // `history`: the output's temporal history (its n narrows the filter), or 0 for the plain filter.
    void run(FrameContext& frame, GLuint irradiance, GLuint history = 0);
    // Filters the glossy VPLs' part at its radius and adds it to `irradiance`; `history` as for run().
    void addGlossyPart(FrameContext& frame, GLuint part, GLuint irradiance, GLuint history = 0);

private:
    // x: from ─► temporary; y: temporary ─► to (added to it for the glossy part).
    void passes(FrameContext& frame, GLuint from, GLuint to, GLuint history, bool glossyPart);
    gl::Texture mTemporary;
};

}  // namespace slc::detail
