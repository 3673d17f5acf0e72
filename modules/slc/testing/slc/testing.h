// SLC's path-forcing hooks: they make a small frame take the paths that large frames or other drivers take
// (VPL buffers in windows, tile lists in windows, storage reads instead of buffer texels), so that the tests
// can compare those paths with the ordinary one bit for bit. Not installed and not for hosts: the module's
// and the engine's tests link them through the slc_testing target.
#pragma once

#include <slc/slc.h>

#include <cstddef>
#include <cstdint>

namespace slc::testing {

// `tiled` keeps its tile lists within this many bytes (0 = the default: the driver's largest storage block,
// at most 128 MiB), culling and shading a class's VPLs in windows of words one after another when they do
// not fit. Not while capturing tile lists (slc::debug::setCaptureTileLists takes one window).
void setTileListBudget(Context& context, std::size_t bytes);
// From the next frame on, each VPL buffer is bound in windows of this many records (a power of two, at
// least 4; 0 = the default: as many as the driver's largest storage block holds, so buffers within one
// block are bound whole), as buffers beyond the block are. More than SLC_MAX_VPL_WINDOWS windows are
// refused, naming the sizes. Throws std::invalid_argument otherwise.
void setVplWindowSites(Context& context, std::uint32_t sites);
// From the next frame on, whether the passes may read the VPL records as buffer texels (true, the default:
// wherever a kind's buffer fits GL_MAX_TEXTURE_BUFFER_SIZE) or always from the storage blocks, as on a
// driver whose buffer textures are smaller (FrameStats::vplTexelReads says which ran).
void setVplTexelReads(Context& context, bool allowed);

}  // namespace slc::testing
