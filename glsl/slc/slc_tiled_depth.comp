// `tiled`, depth passes (per pixel): each receiver adds its view depth to its tile's depth slots with
// atomics (min, max as float bits: depths are positive, so the bits' order is the floats'). Pass 1: slot 0
// (the whole tile) and its sub-tile's slot. Pass 2 (SLC_TILED_HALVES, Settings::halfZLists only): HalfZ
// = the midpoint of slot 0, and the pixel's half's slot (Modified HalfZ's near and far ranges).
#include "common/slc_shared.glsl"
#include "slc/slc_buffers.glsl"
#include "slc/slc_surface.glsl"

#ifndef SLC_TILED_HALVES
#define SLC_TILED_HALVES 0
#endif

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;  // over a class's sub-image

void addDepth(uint slot, uint bits) {
    atomicMin(tileDepths[slot * 2u], bits);
    atomicMax(tileDepths[slot * 2u + 1u], bits);
}

void main() {
    // Dispatched over the classes' sub-images (z = class), so that a group's pixels share a tile and lists.
    int k = int(gl_GlobalInvocationID.z);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) * slcFrame.interleave +
                  ivec2(k % slcFrame.interleave, k / slcFrame.interleave);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    SlcSurface surface = slcDecodeSurface(pixel);
    if (!surface.valid) return;
    float depth = -(slcFrame.view * vec4(surface.position, 1.0)).z;
    SlcTilePixel t = slcTilePixel(pixel, slcFrame.interleave, slcFrame.tile, slcFrame.tileGrid);
    int tiles = slcFrame.tileGrid.x * slcFrame.tileGrid.y;
    uint bits = floatBitsToUint(depth);
#if SLC_TILED_HALVES
    uint whole = slcTileSlot(t.k, t.tile, tiles, 0);
    float halfZ = 0.5 * (uintBitsToFloat(tileDepths[whole * 2u]) + uintBitsToFloat(tileDepths[whole * 2u + 1u]));
    addDepth(slcTileSlot(t.k, t.tile, tiles, SLC_TILE_SLOT_NEAR + (depth < halfZ ? 0 : 1)), bits);
#else
    addDepth(slcTileSlot(t.k, t.tile, tiles, 0), bits);
    addDepth(slcTileSlot(t.k, t.tile, tiles, SLC_TILE_SLOT_SUB + t.subTile), bits);
#endif
}
