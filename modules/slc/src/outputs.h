// The module's outputs as data (after Falcor's channel lists): one row per slc::Output says how the frame
// writes it, and the context's checks, clears, binds and filter passes loop over the rows.
//
//   Output      field            image unit (glossy part)                      format   filtered  view-dependent  written when
//   Irradiance  outIrradiance E  SLC_IMAGE_OUTPUT (SLC_IMAGE_GLOSSY_OUTPUT)      RGBA32F  yes       no              always
//   Specular    outSpecular L_s  SLC_IMAGE_SPECULAR (SLC_IMAGE_GLOSSY_SPECULAR)  RGBA32F  yes       yes             Settings::glossyReceivers
//
// A technique binds them all with FrameOutputs::bindImages and clears them with clear(); a program that
// writes L_s is built with SLC_GLOSSY_RECEIVERS (slc_specular.glsl) where FrameOutputs::has(Specular). A
// new output is one row here, one slc::Output value, and the shader code that writes it.
#pragma once

#include <glkit/gl.h>
#include <slc/slc.h>

#include <array>

namespace slc::detail {

struct OutputChannel {
    Output output;
    const char* field;     // how errors name the host's texture
    const char* quantity;  // what it holds, for errors
    int imageUnit;         // where the passes write it (SLC_IMAGE_*)
    int glossyImageUnit;   // where a pass that shades both kinds writes the glossy VPLs' part (split kinds)
    GLenum format;         // its internal format
    bool filtered;         // filtered as E is when Settings::filter is on
    bool viewDependent;    // changes with the camera: temporal accumulation drops its history when it moves
    bool (*written)(const Settings&);
    const char* writtenWhen;  // the setting that asks for it, for errors (null: always written)
};
// The rows, in slc::Output order.
const std::array<OutputChannel, kOutputCount>& outputChannels();

// The frame's outputs: the host's texture of each channel the settings write, 0 for the others. With split
// kinds (the filter on, K_g < K and a scene with glossy VPLs: SlcFrameUniforms::splitKinds), each output
// also has a texture of the context's for the glossy VPLs' part, which the passes write apart and the
// filter filters at its own radius in the same passes and adds:
//
//   diffuse VPLs ─► output ──────► Filter: output at radius max(K, 2) + glossy part at max(K_g, 2) ─► output
//   glossy VPLs  ─► glossy part ─┘
//
// Each part is the sum of its kind's contributions in the VPL order of every method, so that every method
// still gives nocull's image bit for bit.
struct FrameOutputs {
    Outputs textures;
    Outputs glossyParts;  // all 0 without split kinds
    GlName operator[](Output output) const { return textures[output]; }
    bool has(Output output) const { return textures[output] != 0; }
    bool split() const { return glossyParts[Output::Irradiance] != 0; }
    // What the passes of one kind (SLC_KIND_*) write: the glossy parts for glossy VPLs with split kinds, else
    // the outputs; never with parts of its own.
    FrameOutputs forKind(std::uint32_t kind) const;
    // Binds every output there is at its image unit (read-write: some passes accumulate), and with split
    // kinds every glossy part at its channel's glossyImageUnit.
    void bindImages() const;
    // Clears every output and glossy part there is to `rgba` (passes that accumulate start from it).
    void clear(const float rgba[4]) const;
};

}  // namespace slc::detail
