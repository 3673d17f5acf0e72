// Visibility's alpha masks: glTF MASK materials let the module's shadow rays through where the G-buffer, the
// shadow map and the RSM discard their fragments (the engine's slc::ContextDesc::occlusionGlsl,
// glsl/engine/engine_occlusion.glsl, reads what this builds through slc::FrameInputs::occlusion).
//
//   slcOcclusionData, an RGBA32F buffer texture; every index below 2^24, so exact as a float:
//     texel 0              x = M, the geometry meshes (0: no mask in the scene, the hook answers at once),
//                          y = the masked materials
//     texels 1 .. M        a mesh each, in slc::Geometry order: x = its first primitive, y = its first
//                          triangle record (−1: an opaque mesh), z = its material's first texel
//     material texels      3 a masked material: (layer (−1: no texture), alpha cutoff, alpha factor,
//                          wrap S + 4 · wrap T (0 repeat, 1 mirrored repeat, 2 clamp)), (the UV transform's
//                          2x2 columns), (its offset, 0, 0)
//     triangle records     3 texels a triangle of a masked mesh: (uv0, uv1), (uv2, a0, a1), (a2, 0, 0, 0):
//                          the base colour texture's UVs and the vertex colours' alpha at its corners
//   slcOcclusionTextures, an R8 2D array: the alpha of each masked base colour texture, one layer each,
//                        resampled to the largest of them (at most kMaxMaskLayerSize square)
#pragma once

#include "scene/scene.h"

#include <glkit/gl.h>

#include <slc/slc.h>

#include <string>
#include <vector>

namespace engine {

class AlphaOcclusion {
public:
    // The side of the mask layers' squares, at most: an alpha mask's cut needs no more for a shadow ray.
    static constexpr int kMaxMaskLayerSize = 1024;

    // `meshes`: the scene's meshes the geometry passes, in slc::Geometry order. Messages (masks dropped
    // past the driver's buffer-texture size) go to `log`.
    void build(const Scene& scene, const std::vector<int>& meshes, std::vector<std::string>& log);
    slc::OcclusionInputs inputs() const { return {mDataTexture.id(), mMasks.id()}; }
    int maskedTriangles() const { return mMaskedTriangles; }

private:
    gl::Buffer mData;
    gl::BufferTexture mDataTexture;
    gl::Texture mMasks;
    int mMaskedTriangles = 0;
};

}  // namespace engine
