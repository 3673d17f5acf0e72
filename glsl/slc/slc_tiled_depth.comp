// `tiled`, extent passes (per pixel): each receiver adds its view-space and world positions to its tile's slots with
// atomics (slc_tiled_slots.glsl). Pass 1: its sub-tile's slot. Pass 2 (SLC_TILED_HALVES,
// Settings::halfZLists only): HalfZ = the midpoint of the tile's depths, and the pixel's half's slot
// (Modified HalfZ's near and far ranges).
#include "common/slc_shared.glsl"
#include "slc/slc_surface.glsl"
#include "slc/slc_tiled_slots.glsl"

#ifndef SLC_TILED_HALVES
#define SLC_TILED_HALVES 0
#endif

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;  // over a class's sub-image

void main() {
    // Dispatched over the classes' sub-images (z = class), so that a group's pixels share a tile and lists.
    int k = int(gl_GlobalInvocationID.z);
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) * slcFrame.interleave +
                  ivec2(k % slcFrame.interleave, k / slcFrame.interleave);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    SlcSurface surface = slcDecodeSurface(pixel);
    if (!surface.valid) return;
    vec3 p = vec3(slcFrame.view * vec4(surface.position, 1.0));
    SlcTilePixel t = slcTilePixel(pixel, slcFrame.interleave, slcFrame.tile, slcFrame.tileGrid);
    int tiles = slcFrame.tileGrid.x * slcFrame.tileGrid.y;
#if SLC_TILED_HALVES
    SlcExtent whole = slcTileExtent(t.k, t.tile, tiles);
    float halfZ = 0.5 * (whole.d0 + whole.d1);
    slcAddToSlot(slcTileSlot(t.k, t.tile, tiles, SLC_TILE_SLOT_NEAR + (-p.z < halfZ ? 0 : 1)), p, surface.position);
#else
    slcAddToSlot(slcTileSlot(t.k, t.tile, tiles, t.subTile), p, surface.position);
#endif
}
