// SLC testing and debugging hooks: what the culling methods built, read back from the GPU.
//
// Unstable: these structs follow the methods' internal layouts and may change with them. They cost memory
// and read-backs; nothing here belongs in a host's hot path.
#pragma once

#include <slc/slc.h>

#include <cstdint>
#include <vector>

namespace slc::debug {

// One tile's list from `tiled`: the classIndex (Vpl::classIndex) of each VPL of one kind that survived
// culling against one half (0 = near, 1 = far) of one tile of one class's sub-image. Only the first
// SLC_TILE_CHUNK (4096) VPLs of each class and kind are kept.
struct TileList {
    int interleaveClass = 0, tileX = 0, tileY = 0, half = 0;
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

// From the next frame on, `tiled` keeps its tile lists for tileLists(): a buffer of
// classes × tiles × 2 halves × 2 kinds × 512 B, and a write per tile.
void setCaptureTileLists(Context& context, bool capture);
// The tile lists of the last `tiled` frame rendered with capture on; empty otherwise.
std::vector<TileList> tileLists(Context& context);
// The cluster lists of the last `clustered` frame; empty otherwise.
ClusterLists clusterLists(Context& context);

}  // namespace slc::debug
