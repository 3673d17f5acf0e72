// The per-frame uniform block every module pass reads (layout: SlcFrameUniforms in common/slc_layouts.glsl).
#ifndef SLC_FRAME_GLSL
#define SLC_FRAME_GLSL
#include "common/slc_shared.glsl"
layout(std140, binding = SLC_BINDING_FRAME) uniform SlcFrameBlock { SlcFrameUniforms slcFrame; };
// The frame size in pixels, under the name host decode functions use.
#define slcSize (slcFrame.size)
#endif
