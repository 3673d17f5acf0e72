// The receiver-aware roulette's reduction (Settings::receiverRoulette, with glossy receivers): each class's
// range scale S_k = the largest S(x) = slcReceiverScaleBound over the receivers of the class's glossy group
// (the class's own at K_g = K), from the host's
// G-buffer, into its SlcClassRange (float bits: positive floats order as their bits, so atomicMax on the
// bits is the float max). VplBuffers::resetClassRanges starts every S_k at 1; the range pass then builds
// the class's ranges for δ/S_k, so every method's bounds hold every receiver's raised probability.
//   dispatch over pixels (SLC_PIXEL_GROUP²) ─► classRanges[k].rangeScaleBits
#include "common/slc_shared.glsl"
#define SLC_USES_CLASS_RANGES
#include "slc/slc_buffers.glsl"
#include "slc/slc_specular.glsl"

layout(local_size_x = SLC_PIXEL_GROUP, local_size_y = SLC_PIXEL_GROUP) in;

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, slcSize))) return;
    SlcSurface s = slcDecodeSurface(pixel);
    if (!s.valid) return;
    float bound = slcReceiverOf(s, SLC_RECEIVER_SCALE_MAX).maxScale;  // S(x): it is at most the floor
    // Into the canonical class of the pixel's glossy group, whose scale every member takes (slc_vpl_offsets.comp).
    uint k = uint(slcCanonicalClass(slcPixelClass(pixel, slcFrame.interleave), slcFrame.interleave, slcFrame.glossyInterleave));
    // Most receivers change nothing (S = 1, or below what the class has): read before the atomic.
    if (bound > uintBitsToFloat(classRanges[k].rangeScaleBits)) atomicMax(classRanges[k].rangeScaleBits, floatBitsToUint(bound));
}
