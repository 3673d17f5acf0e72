// The module's outputs as data (after Falcor's channel lists): one row per slc::Output says how the frame
// writes it, and the context's checks, clears, binds and filter passes loop over the rows.
//
//   Output      field            image unit           format     filtered  view-dependent  written when
//   Irradiance  outIrradiance E  SLC_IMAGE_OUTPUT     RGBA32F    yes       no              always
//   Specular    outSpecular L_s  SLC_IMAGE_SPECULAR   RGBA32F    yes       yes             Settings::glossyReceivers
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
    const char* field;      // how errors name the host's texture
    const char* quantity;   // what it holds, for errors
    int imageUnit;          // where the passes write it (SLC_IMAGE_*)
    GLenum format;          // its internal format
    bool filtered;          // filtered as E is when Settings::filter is on
    bool viewDependent;     // changes with the camera: temporal accumulation drops its history when it moves
    bool (*written)(const Settings&);
    const char* writtenWhen;  // the setting that asks for it, for errors (null: always written)
};
// The rows, in slc::Output order.
const std::array<OutputChannel, kOutputCount>& outputChannels();

// The frame's outputs: the host's texture of each channel the settings write, 0 for the others.
struct FrameOutputs {
    Outputs textures;
    GlName operator[](Output output) const { return textures[output]; }
    bool has(Output output) const { return textures[output] != 0; }
    // Binds every output there is at its image unit (read-write: some passes accumulate).
    void bindImages() const;
    // Clears every output there is to `rgba` (passes that accumulate start from it).
    void clear(const float rgba[4]) const;
};

}  // namespace slc::detail
