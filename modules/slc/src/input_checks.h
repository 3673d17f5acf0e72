// Checks of the host's textures against FrameInputs before a frame, so that a mistake is an error naming
// the field instead of a silent E = 0 (an image unit ignores an incomplete or mismatched texture).
#pragma once

#include "outputs.h"

#include <slc/slc.h>

#include <string>

namespace slc::detail {

// Empty when every texture fits, else the reason: a name that is no texture or no GL_TEXTURE_2D; an output
// there is (the channels of outputs.h) that is not of its channel's format, is incomplete (a mipmapping min
// filter over one level) or smaller than inputs.size, or is another output's texture; an input that is an
// output; a G-buffer or depth texture smaller than inputs.size; with the standard RSM layout (standardRsm: no rsmDecodeGlsl), an RSM
// texture missing, not of rsmSize or not of the documented formats; with the host's RSM decode, a non-zero
// RSM name that is no texture.
std::string checkTextures(const FrameInputs& inputs, const FrameOutputs& outputs, bool standardRsm);

// Empty when FrameInputs::occlusion holds what the host's occlusion hook reads (readsData: slcOcclusionData,
// readsTextures: slcOcclusionTextures) and each name given is a texture of its target; else the reason.
std::string checkOcclusionInputs(const OcclusionInputs& occlusion, bool readsData, bool readsTextures,
                                 const std::string& hookName);

// The host's surface textures: FrameInputs::gbuffer[0..3] and depth, the decode's slcGbuffer0..3 and slcDepth.
constexpr int kSurfaceSlots = 5;
std::string surfaceField(int slot);    // "FrameInputs::gbuffer[i]", "FrameInputs::depth"
std::string surfaceSampler(int slot);  // "slcGbuffer<i>", "slcDepth"

}  // namespace slc::detail
