// SLC debugging hooks: what the culling methods built, read back from the GPU. (The tests' path-forcing
// hooks are not installed: modules/slc/testing/slc/testing.h.)
//
// Unstable: these structs follow the methods' internal layouts and may change with them. They cost memory
// and read-backs; nothing here belongs in a host's hot path.
#pragma once

#include <slc/slc.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slc::debug {

// One list from `tiled`, as its pixels walk it: the classIndex (Vpl::classIndex) of each VPL of one kind
// culled into one sub-tile's list (subTile = 0..15, row by row of the tile's 4 × 4; half = -1) or, with
// Settings::halfZLists, one Modified HalfZ half's (half = 0 near, 1 far; subTile = -1) of one tile of one
// class's sub-image. A glossy list is its glossy group's (slcListOwner), which the pixels of every member
// class walk: each member reports it. Lists that no pixel walks (no geometry there) hold stale or no entries.
struct TileList {
    int interleaveClass = 0, tileX = 0, tileY = 0, half = 0, subTile = -1;
    bool glossy = false;
    std::vector<std::uint32_t> vplIndices;
};

// The cluster lists `clustered` built last (the last chunk of the last kind shaded): cluster id =
// slcClusterId(class, tile, tiles, slice, slices) with slice = slcDepthSlice(view depth, sliceNear,
// sliceScale, slices); lists hold class-local VPL indices (Vpl::classIndex) from chunkStart.
struct ClusterLists {
    glm::ivec2 tiles{0, 0};
    int slices = 0;
    float sliceNear = 0.0f, sliceScale = 0.0f;
    std::uint32_t chunkStart = 0;
    std::vector<std::uint32_t> counts, offsets, lists;
};

// From the next frame on, `tiled` keeps its tile lists for tileLists(): a buffer of classes × tiles ×
// 16 lists (2 with halfZLists) × 2 kinds × ⌈most class slots / 32⌉ words, culled in one window (frames too
// large for one storage block are then refused, naming it).
void setCaptureTileLists(Context& context, bool capture);
// The tile lists of the last `tiled` frame rendered with capture on; empty otherwise.
std::vector<TileList> tileLists(Context& context);
// The cluster lists of the last `clustered` frame; empty otherwise.
ClusterLists clusterLists(Context& context);

// Temporal accumulation's history of one output after the last frame (Settings::temporal = Accumulate),
// W × H in GL row order (bottom row first): rgb = the mean of the unfiltered frames, a = the frames n it
// holds (1: this frame alone; 0: no surface). Empty without accumulation or for an output not written.
std::vector<glm::vec4> temporalHistory(Context& context, Output output);

}  // namespace slc::debug
